musb_add_test(tst_learning SOURCES tst_learning.cpp LIBS musb_simulation musb_document TIMEOUT 300)
