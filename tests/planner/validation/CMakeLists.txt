musb_add_test(tst_validation SOURCES tst_validation.cpp LIBS musb_simulation)
