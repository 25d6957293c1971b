musb_add_test(tst_planner SOURCES tst_planner.cpp LIBS musb_simulation TIMEOUT 600)
