musb_add_test(tst_homefile SOURCES tst_homefile.cpp LIBS musb_editing musb_rendering)
