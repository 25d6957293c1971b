musb_add_test(tst_homeloader SOURCES tst_homeloader.cpp LIBS musb_store)
target_include_directories(tst_homeloader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
