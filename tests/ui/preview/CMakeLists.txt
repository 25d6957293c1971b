musb_add_test(tst_preview SOURCES tst_preview.cpp LIBS musb_ui TIMEOUT 120)
