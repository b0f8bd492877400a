# One test per store concern (engine/store/), each on real database files.
foreach(_js_store_test store run_queue results queries read_only_sql merge stored_input)
  jumpsweep_test(${_js_store_test}_test store/${_js_store_test}_test.cpp js_store)
endforeach()
add_test(NAME store_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store/store_cli_test.sh $<TARGET_FILE:jumpsweep>)
add_test(NAME readonly_storage_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/store/readonly_storage_test.sh $<TARGET_FILE:jumpsweep>)
set_tests_properties(readonly_storage_test PROPERTIES SKIP_RETURN_CODE 77)
