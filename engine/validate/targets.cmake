# js_validate: trust in stored optima: re-simulation at finer
# time steps and under perturbed model parameters, and the replay in MuJoCo
# (Debian's libmujoco-dev, C API). Debian's mujocoConfig.cmake lists
# /usr/include/libqhull_r/ as an include directory, which only exists with
# libqhull-dev installed, so the header and library are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

add_library(js_validate
            ${CMAKE_SOURCE_DIR}/engine/validate/resimulate.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/mujoco_model.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/mujoco_replay.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/mujoco_step.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/motor_limits.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/replay_verdict.cpp
            ${CMAKE_SOURCE_DIR}/engine/validate/validation.cpp)
target_include_directories(js_validate SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(js_validate PUBLIC js_search js_store PRIVATE ${MUJOCO_LIBRARY})
