musb_add_test(tst_nav2goals SOURCES tst_nav2goals.cpp LIBS musb_robotlink TIMEOUT 400)
