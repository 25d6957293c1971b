include(${PROJECT_SOURCE_DIR}/tests/store/storebackends.cmake)
musb_add_test(tst_storeschema SOURCES tst_storeschema.cpp LIBS musb_store)
target_include_directories(tst_storeschema PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
musb_store_test_halves(tst_storeschema)
