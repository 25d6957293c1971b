musb_add_test(tst_studiomap SOURCES tst_studiomap.cpp LIBS musb_ui)
