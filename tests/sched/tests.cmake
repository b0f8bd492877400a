# The scheduler (included from tests/CMakeLists.txt).
jumpsweep_test(scheduler_test sched/scheduler_test.cpp js_sched)
