musb_add_test(tst_schedulecommand SOURCES tst_schedulecommand.cpp LIBS Qt6::Core TIMEOUT 600)
target_include_directories(tst_schedulecommand PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(tst_schedulecommand musb)
