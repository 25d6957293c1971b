musb_add_test(tst_conformance SOURCES tst_conformance.cpp LIBS musb_robotlink TIMEOUT 300)
