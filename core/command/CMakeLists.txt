# The `musb` command's subcommands as a library, so that app/musb/main.cpp stays one line.
file(GLOB MUSB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_command STATIC ${MUSB_COMMAND_SOURCES})
target_include_directories(musb_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_command PUBLIC musb_document Qt6::Core Qt6::Gui)
target_compile_definitions(musb_command PRIVATE MUSB_VERSION="${PROJECT_VERSION}")
# Absolute paths only where they are used, so that the other objects are the same in every
# checkout (a compiler cache shares them between work trees).
set_source_files_properties(storeaccess.cpp PROPERTIES COMPILE_DEFINITIONS
  "MUSB_SOURCE_FLOORPLANS=\"${PROJECT_SOURCE_DIR}/floorplans\";MUSB_INSTALL_FLOORPLANS=\"${CMAKE_INSTALL_FULL_DATADIR}/musb-studio/floorplans\"")
target_link_libraries(musb_command PUBLIC musb_store)
target_link_libraries(musb_command PUBLIC musb_robotlink)
musb_build_speed(musb_command PCH ${MUSB_PCH_QT})
target_link_libraries(musb_command PUBLIC musb_calendar)
