musb_add_test(tst_planrenderer SOURCES tst_planrenderer.cpp LIBS musb_document Qt6::Gui TIMEOUT 300)
