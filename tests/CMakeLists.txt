find_package(doctest REQUIRED)

# jumpsweep_test(NAME SOURCE LIBS...): one doctest executable, one CTest test.
function(jumpsweep_test name source)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  target_link_libraries(${name} PRIVATE doctest::doctest ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# Siconos numerics (test-only reference Lemke). Its CMake config is broken on
# Debian (it also forces C++11), so find the header and library directly.
find_path(SICONOS_NUMERICS_INCLUDE_DIR LCP_Solvers.h PATH_SUFFIXES siconos/numerics)
find_path(SICONOS_INCLUDE_DIR SiconosConfig.h PATH_SUFFIXES siconos)
find_library(SICONOS_NUMERICS_LIBRARY siconos_numerics)
add_executable(lcp_test contact/lcp_test.cpp)
target_include_directories(lcp_test PRIVATE ${SICONOS_NUMERICS_INCLUDE_DIR} ${SICONOS_INCLUDE_DIR})
target_link_libraries(lcp_test PRIVATE doctest::doctest js_contact ${SICONOS_NUMERICS_LIBRARY})
add_test(NAME lcp_test COMMAND lcp_test)

# Benchmarks (Google Benchmark): built, run by hand (`build/tests/jumpsweep_bench`).
find_package(benchmark REQUIRED)
add_executable(jumpsweep_bench bench/lcp_bench.cpp bench/sim_bench.cpp)
target_link_libraries(jumpsweep_bench PRIVATE js_run js_pipeline js_sched benchmark::benchmark)

jumpsweep_test(spline_test spline/bspline_test.cpp js_spline)
jumpsweep_test(dynamics_test dynamics/dynamics_test.cpp js_sim)
jumpsweep_test(sim_test sim/simulate_test.cpp js_search)
jumpsweep_test(summary_test sim/summary_test.cpp js_search)
jumpsweep_test(step_ladder_test sim/step_ladder_test.cpp js_search)
jumpsweep_test(spec_test spec/run_spec_test.cpp js_spec)
jumpsweep_test(design_test spec/design_test.cpp js_spec)

add_test(NAME reuse_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/reuse_cli_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME simulate_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_cli_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME git_commit_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/git_commit_test.sh $<TARGET_FILE:jumpsweep>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(git_commit_test PROPERTIES SKIP_RETURN_CODE 77)
jumpsweep_test(progress_test cli/progress_test.cpp js_cli)

include(${CMAKE_CURRENT_SOURCE_DIR}/sweep/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/store/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/sched/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/validate/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tests.cmake)
jumpsweep_test(optimizer_test opt/optimizer_test.cpp js_pipeline)
jumpsweep_test(motor_test motor/motor_test.cpp js_pipeline)
jumpsweep_test(robot_model_test model/robot_model_test.cpp js_model)
jumpsweep_test(leg_geometry_test model/leg_geometry_test.cpp js_pipeline)
jumpsweep_test(run_result_test result/run_result_test.cpp js_result)
jumpsweep_test(output_file_test common/output_file_test.cpp js_common)
jumpsweep_test(report_test report/report_test.cpp js_report)
target_compile_definitions(report_test PRIVATE JUMPSWEEP_REPORTS_DIR="${CMAKE_SOURCE_DIR}/reports"
                           JUMPSWEEP_SWEEPS_DIR="${CMAKE_SOURCE_DIR}/sweeps")
add_test(NAME sweep_resume_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_resume_test.sh $<TARGET_FILE:jumpsweep>)

add_test(NAME dead_worker_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/dead_worker_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME disk_full_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/disk_full_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(disk_full_test PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME figures_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/figures_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(figures_test PROPERTIES SKIP_RETURN_CODE 77)
jumpsweep_test(html_test report/html_test.cpp js_report)
jumpsweep_test(validation_report_test report/validation_report_test.cpp js_report)
jumpsweep_test(cell_test report/cell_test.cpp js_report)
target_compile_definitions(validation_report_test PRIVATE JUMPSWEEP_SWEEPS_DIR="${CMAKE_SOURCE_DIR}/sweeps")
add_test(NAME html_report_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/html_report_test.sh $<TARGET_FILE:jumpsweep>
                 ${CMAKE_CURRENT_BINARY_DIR}/html_report.png)
set_tests_properties(html_report_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME slurm_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(slurm_test PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
jumpsweep_test(search_test search/search_test.cpp js_pipeline)
jumpsweep_test(box_transform_test search/box_transform_test.cpp js_search)
jumpsweep_test(judge_test pipeline/judge_test.cpp js_pipeline)
jumpsweep_test(rescue_test pipeline/rescue_test.cpp js_pipeline)
jumpsweep_test(cross_seed_test crossseed/cross_seed_test.cpp js_crossseed js_sched)
jumpsweep_test(stored_starts_test crossseed/stored_starts_test.cpp js_crossseed js_sched)
jumpsweep_test(robust_test crossseed/robust_test.cpp js_crossseed js_sched js_validate)

# Search quality per unit of time (run by hand; see its header).
add_executable(jumpsweep_search_bench bench/search_quality.cpp)
target_link_libraries(jumpsweep_search_bench PRIVATE js_pipeline js_crossseed js_store js_ridge_walk TBB::tbb)
jumpsweep_test(best_known_test opt/best_known_test.cpp js_spec)
target_compile_definitions(best_known_test PRIVATE JUMPSWEEP_REPORTS_DIR="${CMAKE_SOURCE_DIR}/reports")
jumpsweep_test(ridge_walk_test opt/ridge_walk_test.cpp js_ridge_walk js_spec)
target_compile_definitions(ridge_walk_test PRIVATE JUMPSWEEP_REPORTS_DIR="${CMAKE_SOURCE_DIR}/reports")
# Documentation checks: docs/run-keys.md's table is `jumpsweep keys` verbatim, and every
# relative link of README.md, MODEL.md, docs/ and reports/ names a file (and heading) that exists.
add_test(NAME run_keys_doc_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_keys_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME docs_links_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/links_test.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layering_test  # docs/architecture.md's layers against every #include
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/layering_test.py ${CMAKE_SOURCE_DIR})
if(TARGET _jumpsweep)
  add_test(NAME leg_study_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/leg_study_test.sh $<TARGET_FILE:jumpsweep>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/python)
endif()
add_test(NAME actuator_study_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/actuator_study_test.sh $<TARGET_FILE:jumpsweep>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(actuator_study_test PROPERTIES TIMEOUT 600)
add_test(NAME moved_binary_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/moved_binary_test.sh $<TARGET_FILE:jumpsweep>
                 ${CMAKE_SOURCE_DIR})
add_test(NAME hostile_input_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_input_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(hostile_input_test PROPERTIES TIMEOUT 600)
add_test(NAME database_input_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/database_input_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(database_input_test PROPERTIES TIMEOUT 600)
add_test(NAME kill_soak_test
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/kill_soak.sh $<TARGET_FILE:jumpsweep> --runs 30 --kills 5 --cross-seed)
set_tests_properties(kill_soak_test PROPERTIES TIMEOUT 300)

# Test tiers (docs/testing.md). Every test has exactly one label:
# The Python module (python/, docs/python.md) under Debian's pytest, against the CLI.
if(TARGET _jumpsweep)
  add_test(NAME python_module_test
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module_test PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;JUMPSWEEP_BIN=$<TARGET_FILE:jumpsweep>;JUMPSWEEP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()

#   unit         one component in memory, seconds;
#   integration  the binary, a real database file, MuJoCo, several components;
#   slow         minutes, or a second toolchain or service: the libFuzzer run
#                (a clang tree of its own), Slurm, the headless browser, the kill soak,
#                sweep resume under kills and shard layouts.
# `scripts/test.sh` runs every tier; `scripts/test.sh fast` runs unit and
# integration. A test in no list (or in two) stops the configuration.
set(JS_UNIT_TESTS lcp_test spline_test dynamics_test sim_test summary_test step_ladder_test
    spec_test design_test progress_test sweep_test store_test run_queue_test results_test queries_test
    read_only_sql_test merge_test stored_input_test motor_test html_test search_test box_transform_test
    judge_test rescue_test report_test validation_report_test cell_test best_known_test ridge_walk_test
    fuzz_replay_sweep fuzz_replay_query fuzz_replay_json
    replay_verdict_test robot_model_test leg_geometry_test run_result_test output_file_test layering_test)
set(JS_INTEGRATION_TESTS reuse_cli_test simulate_cli_test git_commit_test store_cli_test
    readonly_storage_test scheduler_test mujoco_replay_test resimulate_test validate_cli_test
    optimizer_test dead_worker_test disk_full_test figures_test
    cross_seed_test stored_starts_test robust_test run_keys_doc_test docs_links_test
    moved_binary_test hostile_input_test database_input_test actuator_study_test
    python_module_test leg_study_test)
set(JS_SLOW_TESTS fuzz_short_test slurm_test html_report_test kill_soak_test sweep_resume_test)
get_property(_js_tests DIRECTORY PROPERTY TESTS)
foreach(_t IN LISTS _js_tests)
  set(_tiers "")
  foreach(_tier unit integration slow)
    string(TOUPPER ${_tier} _upper)
    if(_t IN_LIST JS_${_upper}_TESTS)
      list(APPEND _tiers ${_tier})
    endif()
  endforeach()
  list(LENGTH _tiers _n)
  if(NOT _n EQUAL 1)
    message(FATAL_ERROR "test '${_t}' needs exactly one tier (unit, integration, slow) in tests/CMakeLists.txt; has: '${_tiers}'")
  endif()
  set_property(TEST ${_t} APPEND PROPERTY LABELS ${_tiers})
endforeach()
foreach(_tier unit integration slow)
  string(TOUPPER ${_tier} _upper)
  foreach(_t IN LISTS JS_${_upper}_TESTS)
    if(NOT _t IN_LIST _js_tests)
      message(FATAL_ERROR "tests/CMakeLists.txt lists '${_t}' as ${_tier}, but there is no such test")
    endif()
  endforeach()
endforeach()
