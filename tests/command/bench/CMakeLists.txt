musb_add_test(tst_benchcommand SOURCES tst_benchcommand.cpp LIBS musb_editing musb_rendering TIMEOUT 300)
add_dependencies(tst_benchcommand musb)
