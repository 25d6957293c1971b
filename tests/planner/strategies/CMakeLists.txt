musb_add_test(tst_strategies SOURCES tst_strategies.cpp LIBS musb_planner TIMEOUT 300)
