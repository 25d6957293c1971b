# The studio's widgets (Qt Widgets): the floor canvas, its tools and the panels. core/ never links it.
file(GLOB MUSB_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/canvas/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preview/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp)
add_library(musb_ui STATIC ${MUSB_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/musb-studio.qrc)
set_target_properties(musb_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(musb_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(musb_ui PUBLIC musb_document Qt6::Widgets Qt6::PrintSupport)
if(TARGET musb_robotlink)
  target_link_libraries(musb_ui PUBLIC musb_robotlink)
endif()
if(TARGET musb_store)
  target_link_libraries(musb_ui PUBLIC musb_store)
  target_compile_definitions(musb_ui PUBLIC MUSB_HAVE_STORE)
endif()
# Boost.Geometry and Qt Widgets headers dominate compile time on this 2-core machine.
musb_build_speed(musb_ui PCH ${MUSB_PCH_QT} <QtWidgets/QtWidgets>)
