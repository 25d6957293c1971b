musb_add_test(tst_rosbridgelink SOURCES tst_rosbridgelink.cpp LIBS musb_robotlink TIMEOUT 300)
