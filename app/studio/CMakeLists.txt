add_executable(musb-studio main.cpp)
target_link_libraries(musb-studio PRIVATE musb_ui)
target_compile_definitions(musb-studio PRIVATE PROJECT_VERSION="${PROJECT_VERSION}")
install(TARGETS musb-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/musb-studio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/musb-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
