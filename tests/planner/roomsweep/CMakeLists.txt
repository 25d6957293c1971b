musb_add_test(tst_roomsweep SOURCES tst_roomsweep.cpp LIBS musb_editing musb_rendering TIMEOUT 300)
