# The studio's widgets, driven offscreen with synthetic input (QGIS's vertex-tool tests are the model).
if(TARGET musb_ui)
  add_subdirectory(flooreditor)
  add_subdirectory(scheduleeditor)
  add_subdirectory(mainwindow)
  add_subdirectory(bench)
endif()
