jumpsweep_test(store_test store/store_test.cpp js_store)
add_test(NAME store_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store/store_cli_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME readonly_storage_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store/readonly_storage_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(readonly_storage_test PROPERTIES SKIP_RETURN_CODE 77)
