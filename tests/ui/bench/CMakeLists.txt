musb_add_test(tst_studiobench SOURCES tst_studiobench.cpp LIBS musb_ui TIMEOUT 300)
