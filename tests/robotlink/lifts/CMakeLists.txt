musb_add_test(tst_lifts SOURCES tst_lifts.cpp LIBS musb_robotlink TIMEOUT 300)
