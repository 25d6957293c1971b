add_subdirectory(command)
add_executable(musb main.cpp)
target_link_libraries(musb PRIVATE musb_command)
install(TARGETS musb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
