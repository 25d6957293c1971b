musb_add_test(tst_inspectcommand SOURCES tst_inspectcommand.cpp LIBS musb_document TIMEOUT 300)
add_dependencies(tst_inspectcommand musb)
