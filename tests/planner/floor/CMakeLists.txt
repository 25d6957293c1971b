musb_add_test(tst_floor SOURCES tst_floor.cpp LIBS musb_simulation)
