musb_add_test(tst_strategies SOURCES tst_strategies.cpp LIBS musb_simulation TIMEOUT 300)
