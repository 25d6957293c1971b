musb_add_test(tst_mainwindow SOURCES tst_mainwindow.cpp LIBS musb_ui)
