include(${PROJECT_SOURCE_DIR}/tests/store/storebackends.cmake)
musb_add_test(tst_storepersonal SOURCES tst_storepersonal.cpp LIBS musb_store musb_planning)
target_include_directories(tst_storepersonal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
musb_store_test_halves(tst_storepersonal)
