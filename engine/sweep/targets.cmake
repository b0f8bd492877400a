# Sweep files: parse, validate, expand into unique runs (included from the top-level CMakeLists.txt).
add_library(js_sweep ${CMAKE_SOURCE_DIR}/engine/sweep/sweep.cpp
            ${CMAKE_SOURCE_DIR}/engine/sweep/strict_json.cpp)
target_link_libraries(js_sweep PUBLIC js_spec nlohmann_json::nlohmann_json)
