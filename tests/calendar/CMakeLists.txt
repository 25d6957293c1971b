# Schedules from calendars (issue 16): one folder per unit of core/calendar, and the benchmark.
add_subdirectory(icalendarreader)
add_subdirectory(scheduleimport)
add_subdirectory(bench)
