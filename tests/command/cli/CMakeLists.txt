musb_add_test(tst_clicommand SOURCES tst_clicommand.cpp LIBS musb_editing musb_rendering TIMEOUT 300)
add_dependencies(tst_clicommand musb)
