musb_add_test(tst_mapunderlay SOURCES tst_mapunderlay.cpp LIBS musb_document)
