# Not a test: `calendar_bench` imports a generated 500-event iCalendar file into the default home
# and prints the median of repeated runs (issue 16's target: under 200 ms).
add_executable(calendar_bench calendarbench.cpp)
target_link_libraries(calendar_bench PRIVATE musb_calendar)
target_compile_definitions(calendar_bench PRIVATE MUSB_FLOORPLANS="${PROJECT_SOURCE_DIR}/floorplans")
