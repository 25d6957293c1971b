musb_add_test(tst_preview SOURCES tst_preview.cpp LIBS musb_ui TIMEOUT 120)
musb_add_test(tst_searchpanel SOURCES tst_searchpanel.cpp LIBS musb_ui)
musb_add_test(tst_previewexport SOURCES tst_previewexport.cpp LIBS musb_ui)
musb_add_test(tst_sightings SOURCES tst_sightings.cpp LIBS musb_ui TIMEOUT 120)
