musb_add_test(tst_robotsim SOURCES tst_robotsim.cpp LIBS musb_robotlink TIMEOUT 300)
