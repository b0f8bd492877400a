# Suites of engine/validate (included from tests/CMakeLists.txt).
jumpsweep_test(mujoco_replay_test validate/mujoco_replay_test.cpp js_validate)
jumpsweep_test(resimulate_test validate/resimulate_test.cpp js_validate)
