# The fuzz harnesses in the normal suite (included from tests/CMakeLists.txt).
# fuzz_replay_<harness>: the harness without libFuzzer, replaying its
# checked-in corpus (seeds and regression inputs) on every build.
foreach(_fuzz sweep query json)
  add_executable(fuzz_replay_${_fuzz} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${_fuzz}_fuzz.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
  add_test(NAME fuzz_replay_${_fuzz}
           COMMAND fuzz_replay_${_fuzz} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${_fuzz})
endforeach()
target_link_libraries(fuzz_replay_sweep PRIVATE js_sweep)
target_link_libraries(fuzz_replay_query PRIVATE js_store)
target_link_libraries(fuzz_replay_json PRIVATE js_sweep)
# A short libFuzzer run of each harness (scripts/fuzz.sh, 20 s each) in
# build/build-fuzz; skipped (77) without clang and libFuzzer.
add_test(NAME fuzz_short_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh 20)
set_tests_properties(fuzz_short_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200
                     ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/build-fuzz")
