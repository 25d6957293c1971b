# Not a test: `planner_bench` prints the literal planner's timings on the corridor home (medians of
# repeated runs; docs/speed.md). Speed is measured here, never asserted by a test.
add_executable(planner_bench plannerbench.cpp)
target_link_libraries(planner_bench PRIVATE musb_simulation)
