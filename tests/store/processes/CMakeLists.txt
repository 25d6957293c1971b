include(${PROJECT_SOURCE_DIR}/tests/store/storebackends.cmake)
# A helper process writes to the store while the test kills it or races it.
add_executable(store_helper storehelper.cpp)
target_link_libraries(store_helper PRIVATE musb_store Qt6::Test)
target_include_directories(store_helper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

musb_add_test(tst_storeprocesses SOURCES tst_storeprocesses.cpp LIBS musb_store TIMEOUT 600)
target_include_directories(tst_storeprocesses PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(tst_storeprocesses PRIVATE STORE_HELPER="$<TARGET_FILE:store_helper>")
add_dependencies(tst_storeprocesses store_helper)
musb_store_test_halves(tst_storeprocesses)
