musb_add_test(tst_flooreditor SOURCES tst_flooreditor.cpp LIBS musb_ui)
