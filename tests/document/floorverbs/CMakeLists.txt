musb_add_test(tst_floorverbs SOURCES tst_floorverbs.cpp LIBS musb_document)
