musb_add_test(tst_belief SOURCES tst_belief.cpp LIBS musb_simulation TIMEOUT 300)
