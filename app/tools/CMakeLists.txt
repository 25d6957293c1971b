# Developer tools: generated homes (the checked-in default home, synthetic benchmark homes).
add_executable(musb-generate musb-generate.cpp)
target_link_libraries(musb-generate PRIVATE musb_editing musb_rendering)
