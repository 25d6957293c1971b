# Schedules from the home's calendars (issue 16): iCalendar through libical, CSV, and export
# (QtCore + the document layer + libical; never Widgets).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBICAL REQUIRED IMPORTED_TARGET libical)
musb_core_library(musb_calendar QT LINKS musb_document)
target_link_libraries(musb_calendar PRIVATE PkgConfig::LIBICAL)
