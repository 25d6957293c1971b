add_subdirectory(musb)
