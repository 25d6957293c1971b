musb_add_test(tst_floorgenerator SOURCES tst_floorgenerator.cpp LIBS musb_simulation TIMEOUT 120)
