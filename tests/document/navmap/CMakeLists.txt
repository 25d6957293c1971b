musb_add_test(tst_navmap SOURCES tst_navmap.cpp LIBS musb_editing musb_rendering)
