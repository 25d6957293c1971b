musb_add_test(tst_navmap SOURCES tst_navmap.cpp LIBS musb_document)
