# The home file reader's faults as templates (issue 29, item 5): English as musb printed it, and a
# template for the studio's language behind every fault. Qt Core and the document layer only.
musb_add_test(tst_readerfaults SOURCES tst_readerfaults.cpp LIBS musb_document)
