musb_add_test(tst_studiobench SOURCES tst_studiobench.cpp LIBS musb_ui TIMEOUT 300)
musb_add_test(preview_bench SOURCES preview_bench.cpp LIBS musb_ui TIMEOUT 300)
