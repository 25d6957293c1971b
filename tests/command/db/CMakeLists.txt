musb_add_test(tst_dbcommand SOURCES tst_dbcommand.cpp LIBS musb_store TIMEOUT 600)
target_include_directories(tst_dbcommand PRIVATE ${PROJECT_SOURCE_DIR}/tests/store)
add_dependencies(tst_dbcommand musb)
