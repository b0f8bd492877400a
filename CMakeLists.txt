cmake_minimum_required(VERSION 3.18)
project(jumpsweep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code: the static libraries also link into the Python
# extension module (python/targets.cmake).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# All dependencies are Debian packages (see README, "Dependencies").
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

# libFuzzer harnesses (tests/fuzz/, scripts/fuzz.sh): clang only, in a build
# directory of their own, every target instrumented for coverage and built
# with AddressSanitizer and UndefinedBehaviorSanitizer. Build the fuzz_*
# targets there (they need only js_sweep and js_store), not `all`.
option(JUMPSWEEP_FUZZ "Build the libFuzzer harnesses (clang; see scripts/fuzz.sh)" OFF)
if(JUMPSWEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
            "JUMPSWEEP_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# One target per concept folder under engine/.
add_library(js_common engine/common/host.cpp engine/common/output_file.cpp)
target_include_directories(js_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(js_common PUBLIC Eigen3::Eigen)
# ceres/jet.h only (header): the Jet type for code templated on the scalar.
target_include_directories(js_common SYSTEM PUBLIC ${CERES_INCLUDE_DIRS})

add_library(js_contact INTERFACE)
target_link_libraries(js_contact INTERFACE js_common)

add_library(js_spline engine/spline/bspline.cpp engine/spline/joint_splines.cpp
            engine/spline/speed_peaks.cpp)
target_link_libraries(js_spline PUBLIC js_common)

add_library(js_model engine/model/robot_model.cpp)
target_link_libraries(js_model PUBLIC js_common)

add_library(js_dynamics INTERFACE)  # header-only, templated on the scalar
target_link_libraries(js_dynamics INTERFACE js_model)

add_library(js_sim engine/sim/engagement.cpp engine/sim/simulate_double.cpp
            engine/sim/summary.cpp engine/sim/timeseries.cpp engine/sim/simulate_jet.cpp
            engine/sim/step_ladder.cpp)
target_link_libraries(js_sim PUBLIC js_dynamics js_contact js_spline js_model
                      nlohmann_json::nlohmann_json)

# A run: its keys (one definition each), the resolved RunSpec and its key.
add_library(js_spec engine/spec/run_keys.cpp engine/spec/run_spec.cpp engine/spec/run_motion.cpp
            engine/spec/motion_judge.cpp
            engine/spec/design.cpp engine/spec/robust.cpp)
target_link_libraries(js_spec PUBLIC js_sim nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)

# A run's outcome as plain data (what the store writes and the report reads).
add_library(js_result engine/result/run_result.cpp)
target_link_libraries(js_result PUBLIC js_spec)

add_library(js_search engine/search/cmaes.cpp engine/search/motion_score.cpp
            engine/search/global_search.cpp engine/search/initial_guess.cpp
            engine/search/box_transform.cpp engine/search/search_stop.cpp)
target_link_libraries(js_search PUBLIC js_spec)

# The penalty problem and its LM solve (the Jet translation units).
add_library(js_opt engine/opt/jump_cost.cpp engine/opt/lm_solve.cpp engine/opt/gradient_check.cpp)
target_link_libraries(js_opt PUBLIC js_spec Ceres::ceres)

# The ridge walk (SLP on the §7 rules, GLPK's simplex): a run's last global
# step (engine/pipeline/walk.h) and the search-quality benchmark's `walk`.
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(js_ridge_walk engine/opt/linear_program.cpp engine/opt/ridge_walk.cpp)
target_link_libraries(js_ridge_walk PUBLIC js_sim PRIVATE ${GLPK_LIBRARY})

# One run's pipeline: its Judge, the search's score, the stages, the winner.
add_library(js_pipeline engine/pipeline/judge.cpp engine/pipeline/search_score.cpp
            engine/pipeline/row_judge.cpp engine/pipeline/local_solve.cpp engine/pipeline/winner.cpp
            engine/pipeline/rescue.cpp engine/pipeline/walk.cpp engine/pipeline/optimize.cpp)
target_link_libraries(js_pipeline PUBLIC js_opt js_ridge_walk js_search js_result)

# Targets owned by their folders (included when present).
include(engine/sweep/targets.cmake)
include(engine/store/targets.cmake)
include(engine/validate/targets.cmake)

add_library(js_sched engine/sched/scheduler.cpp)
target_link_libraries(js_sched PUBLIC js_store js_sweep js_pipeline TBB::tbb)

add_library(js_crossseed engine/crossseed/cross_seed.cpp engine/crossseed/stored_starts.cpp)
target_link_libraries(js_crossseed PUBLIC js_store js_sweep js_pipeline TBB::tbb)

include(engine/report/embedded.cmake)  # JS_REPORT_EMBEDDED_CPP: paper values, tables' sweeps
add_library(js_report engine/report/report.cpp engine/report/cell.cpp engine/report/lookup.cpp
            engine/report/paper_tables.cpp engine/report/paper_values.cpp engine/report/format.cpp
            engine/report/html_text.cpp engine/report/html_run_data.cpp engine/report/html_run_page.cpp
            engine/report/html_page.cpp engine/report/html_heat_map.cpp engine/report/stick_figure.cpp
            engine/report/html_motion.cpp engine/report/html_run_summary.cpp
            engine/report/html_phase_timeline.cpp engine/report/html_compare.cpp
            engine/report/html_codesign.cpp engine/report/validation_report.cpp
            ${JS_REPORT_EMBEDDED_CPP})
target_link_libraries(js_report PUBLIC js_store js_sweep)

# The git commit recorded with every run, read at build time into a
# generated header (rewritten only when the commit changes).
set(JS_GIT_COMMIT_HEADER ${CMAKE_BINARY_DIR}/generated/engine/run/git_commit.h)
add_custom_target(js_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -DOUTPUT=${JS_GIT_COMMIT_HEADER}
                          -P ${CMAKE_SOURCE_DIR}/engine/run/git_commit.cmake
                  BYPRODUCTS ${JS_GIT_COMMIT_HEADER}
                  COMMENT "Reading the git commit" VERBATIM)

# The run layer: one simulation, one optimization, one sweep, as the CLI and
# the Python module call them (engine/run/).
add_library(js_run engine/run/simulate_run.cpp engine/run/optimize_run.cpp
            engine/run/sweep_run.cpp engine/run/versions.cpp)
add_dependencies(js_run js_git_commit)
target_include_directories(js_run PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(js_run PRIVATE JUMPSWEEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(js_run PUBLIC js_pipeline js_sched js_crossseed js_store js_sweep TBB::tbb)

add_library(js_cli engine/cli/command_line.cpp engine/cli/simulate_command.cpp engine/cli/optimize_command.cpp
            engine/cli/run_command.cpp engine/cli/db_commands.cpp engine/cli/report_command.cpp
            engine/cli/motion_print.cpp engine/cli/progress.cpp engine/cli/args.cpp
            engine/cli/keys_command.cpp engine/cli/validate_command.cpp engine/cli/checked_stdout.cpp)
target_link_libraries(js_cli PUBLIC js_run js_sim js_pipeline js_sched js_crossseed js_store js_sweep js_report js_validate
                      TBB::tbb)

add_executable(jumpsweep engine/cli/main.cpp)
target_link_libraries(jumpsweep PRIVATE js_cli)

option(JUMPSWEEP_BUILD_PYTHON "Build the Python module (python/; docs/python.md)" ON)
if(JUMPSWEEP_BUILD_PYTHON AND NOT JUMPSWEEP_FUZZ)
  include(python/targets.cmake)
endif()

option(JUMPSWEEP_BUILD_TESTS "Build the doctest suites" ON)
if(JUMPSWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JUMPSWEEP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
