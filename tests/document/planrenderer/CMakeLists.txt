musb_add_test(tst_planrenderer SOURCES tst_planrenderer.cpp LIBS musb_editing musb_rendering Qt6::Gui TIMEOUT 300)
