# Suites of engine/validate (included from tests/CMakeLists.txt).
jumpsweep_test(mujoco_replay_test validate/mujoco_replay_test.cpp js_validate)
jumpsweep_test(resimulate_test validate/resimulate_test.cpp js_validate)
add_test(NAME validate_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate/validate_cli_test.sh $<TARGET_FILE:jumpsweep>)
jumpsweep_test(replay_verdict_test validate/replay_verdict_test.cpp js_validate)
