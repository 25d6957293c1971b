# Not a test: `store_bench` measures the issue's speed targets (import the default home ≤ 200 ms;
# open the store and load a home for planning ≤ 50 ms on SQLite) and prints the figures.
add_executable(store_bench storebench.cpp)
target_link_libraries(store_bench PRIVATE musb_store Qt6::Test)
target_include_directories(store_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(store_bench PRIVATE MUSB_FLOORPLANS="${PROJECT_SOURCE_DIR}/floorplans")
