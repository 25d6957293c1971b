# Schedules from the home's calendars (issue 16): iCalendar through libical, CSV, and export
# (QtCore + the document layer + libical; never Widgets).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBICAL REQUIRED IMPORTED_TARGET libical)
file(GLOB MUSB_CALENDAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_calendar STATIC ${MUSB_CALENDAR_SOURCES})
target_include_directories(musb_calendar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_calendar PUBLIC musb_document Qt6::Core PRIVATE PkgConfig::LIBICAL)
musb_build_speed(musb_calendar PCH ${MUSB_PCH_QT})
