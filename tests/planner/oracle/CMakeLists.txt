musb_add_test(tst_oracle SOURCES tst_oracle.cpp LIBS musb_simulation TIMEOUT 300)
