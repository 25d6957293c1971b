musb_add_test(tst_simulator SOURCES tst_simulator.cpp LIBS musb_planner TIMEOUT 300)
