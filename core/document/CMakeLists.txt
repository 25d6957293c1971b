# The document layer: home files, rendering (QtCore/Gui/Svg, never Widgets).
file(GLOB MUSB_DOCUMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_document STATIC ${MUSB_DOCUMENT_SOURCES})
target_include_directories(musb_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_document PUBLIC musb_planner Qt6::Core Qt6::Gui Qt6::Svg)
# Absolute paths only where they are used, so that the other objects are the same in every
# checkout (a compiler cache shares them between work trees).
set_source_files_properties(homelocation.cpp PROPERTIES COMPILE_DEFINITIONS
  "MUSB_SOURCE_FLOORPLANS=\"${PROJECT_SOURCE_DIR}/floorplans\";MUSB_INSTALL_FLOORPLANS=\"${CMAKE_INSTALL_FULL_DATADIR}/musb-studio/floorplans\"")
musb_build_speed(musb_document PCH ${MUSB_PCH_QT})
