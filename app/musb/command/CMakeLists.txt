# The `musb` command's subcommands as a library, so that app/musb/main.cpp stays one line and the
# tests call them in-process. A front-end, like ui/: it only calls the layers of core/.
file(GLOB MUSB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_command STATIC ${MUSB_COMMAND_SOURCES})
target_include_directories(musb_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_command PUBLIC musb_editing musb_rendering musb_store musb_robotlink
                      musb_calendar)
target_compile_definitions(musb_command PRIVATE MUSB_VERSION="${PROJECT_VERSION}")
musb_build_speed(musb_command PCH ${MUSB_PCH_QT})
