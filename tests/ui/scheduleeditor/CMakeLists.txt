musb_add_test(tst_scheduleeditor SOURCES tst_scheduleeditor.cpp LIBS musb_ui)
