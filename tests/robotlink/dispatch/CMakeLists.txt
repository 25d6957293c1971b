musb_add_test(tst_dispatchcli SOURCES tst_dispatchcli.cpp LIBS musb_robotlink TIMEOUT 400)
add_dependencies(tst_dispatchcli musb)
