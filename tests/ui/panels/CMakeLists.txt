musb_add_test(tst_residentspanel SOURCES tst_residentspanel.cpp LIBS musb_ui)
