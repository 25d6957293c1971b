musb_add_test(tst_timeplot SOURCES tst_timeplot.cpp LIBS musb_editing musb_rendering Qt6::Gui)
