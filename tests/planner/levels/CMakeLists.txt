musb_add_test(tst_levels SOURCES tst_levels.cpp LIBS musb_simulation)
