include(${PROJECT_SOURCE_DIR}/tests/store/storebackends.cmake)
musb_add_test(tst_storehomes SOURCES tst_storehomes.cpp LIBS musb_store)
target_include_directories(tst_storehomes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
musb_store_test_halves(tst_storehomes)
