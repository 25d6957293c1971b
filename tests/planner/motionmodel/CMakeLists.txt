musb_add_test(tst_motionmodel SOURCES tst_motionmodel.cpp LIBS musb_simulation TIMEOUT 120)
