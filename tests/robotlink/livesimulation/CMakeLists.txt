musb_add_test(tst_livesimulation SOURCES tst_livesimulation.cpp LIBS musb_robotlink TIMEOUT 300)
