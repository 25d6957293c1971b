# The home as a document: home files (SPEC §3) and their reader, the map underlay and nav2 maps,
# where homes are found, a plan as JSON, schedule conflicts. QtCore/Gui, never Widgets.
musb_core_library(musb_document QT LINKS musb_planning Qt6::Core Qt6::Gui)
# Absolute paths only where they are used, so that the other objects are the same in every
# checkout (a compiler cache shares them between work trees).
set_source_files_properties(homelocation.cpp PROPERTIES COMPILE_DEFINITIONS
  "MUSB_SOURCE_FLOORPLANS=\"${PROJECT_SOURCE_DIR}/floorplans\";MUSB_INSTALL_FLOORPLANS=\"${CMAKE_INSTALL_FULL_DATADIR}/musb-studio/floorplans\"")
