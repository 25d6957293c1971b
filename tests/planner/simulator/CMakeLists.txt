musb_add_test(tst_simulator SOURCES tst_simulator.cpp LIBS musb_simulation TIMEOUT 300)
