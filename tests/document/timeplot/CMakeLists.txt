musb_add_test(tst_timeplot SOURCES tst_timeplot.cpp LIBS musb_document Qt6::Gui)
