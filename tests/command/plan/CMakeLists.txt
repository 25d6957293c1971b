musb_add_test(tst_plancommand SOURCES tst_plancommand.cpp LIBS musb_editing musb_rendering TIMEOUT 300)
add_dependencies(tst_plancommand musb)
