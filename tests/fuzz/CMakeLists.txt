# libFuzzer harnesses (top-level -DJUMPSWEEP_FUZZ=ON, clang; scripts/fuzz.sh).
# Each links only the library it fuzzes.
foreach(_fuzz sweep query json)
  add_executable(fuzz_${_fuzz} ${CMAKE_CURRENT_SOURCE_DIR}/${_fuzz}_fuzz.cpp)
  target_link_options(fuzz_${_fuzz} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_sweep PRIVATE js_sweep)
target_link_libraries(fuzz_query PRIVATE js_store)
target_link_libraries(fuzz_json PRIVATE js_sweep)
add_custom_target(fuzz DEPENDS fuzz_sweep fuzz_query fuzz_json)
