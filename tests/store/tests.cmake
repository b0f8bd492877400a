jumpsweep_test(store_test store/store_test.cpp js_store)
add_test(NAME store_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store/store_cli_test.sh $<TARGET_FILE:jumpsweep>)
