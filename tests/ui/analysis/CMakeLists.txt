if(TARGET musb_ui)
  musb_add_test(tst_analysis SOURCES tst_analysis.cpp LIBS musb_ui TIMEOUT 300)
endif()
