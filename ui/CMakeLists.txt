# The studio's widgets (Qt Widgets): the floor canvas, its tools and the panels. core/ never links it.
file(GLOB MUSB_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/canvas/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preview/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/schedules/*.cpp)
add_library(musb_ui STATIC ${MUSB_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/musb-studio.qrc)
set_target_properties(musb_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(musb_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})
# QtKeychain keeps the robot's token and database passwords in the desktop's keychain (Secret
# Service, KWallet), never in the settings file; without one the studio remembers none (ui/keychain.h).
find_package(Qt6Keychain REQUIRED)
target_link_libraries(musb_ui PUBLIC musb_editing musb_rendering musb_calendar musb_store musb_robotlink
                      Qt6::Widgets Qt6::PrintSupport qt6keychain)
# Boost.Geometry and Qt Widgets headers dominate compile time on this 2-core machine.
musb_build_speed(musb_ui PCH ${MUSB_PCH_QT} ${MUSB_PCH_WIDGETS})

# The studio's translations (resources/translations/*.ts), kept with lupdate (`ninja
# update_translations`) and compiled by lrelease into the library's resources (:/i18n/*.qm).
# core/editing's undo texts, core/document's messages and core/rendering's exports reach the studio's
# screen, and so do validation's, the planner's and the robot link's messages, marked
# QT_TRANSLATE_NOOP("Issue", …) (core/model/issuetext.h): lupdate reads them all.
# `musb` installs no translator and stays English.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
file(GLOB MUSB_TR_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/document/*.cpp
     ${PROJECT_SOURCE_DIR}/core/editing/*.cpp ${PROJECT_SOURCE_DIR}/core/rendering/*.cpp
     ${PROJECT_SOURCE_DIR}/core/model/*.cpp ${PROJECT_SOURCE_DIR}/core/planning/*.cpp
     ${PROJECT_SOURCE_DIR}/core/robotlink/*.cpp)
qt_add_translations(musb_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/musb-studio_de.ts
  SOURCES ${MUSB_UI_SOURCES} ${MUSB_TR_SOURCES} ${PROJECT_SOURCE_DIR}/app/studio/main.cpp
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none
  RESOURCE_PREFIX /i18n)
# English needs a catalogue only for its plural forms: tr("%n room(s) entered", nullptr, n) shows
# "1 room entered" / "3 rooms entered". lupdate -pluralonly keeps musb-studio_en.ts to the %n
# messages (what Qt 6.7's PLURALS_TS_FILE does; Debian 12 has Qt 6.4). The same update_translations.
set(MUSB_PLURALS_TS ${PROJECT_SOURCE_DIR}/resources/translations/musb-studio_en.ts)
set(MUSB_PLURALS_QM ${CMAKE_CURRENT_BINARY_DIR}/musb-studio_en.qm)
qt_add_lupdate(musb_ui_plurals
  TS_FILES ${MUSB_PLURALS_TS}
  SOURCES ${MUSB_UI_SOURCES} ${MUSB_TR_SOURCES} ${PROJECT_SOURCE_DIR}/app/studio/main.cpp
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}
  OPTIONS -no-obsolete -locations none -pluralonly)
add_custom_command(OUTPUT ${MUSB_PLURALS_QM}
  COMMAND Qt6::lrelease ${MUSB_PLURALS_TS} -qm ${MUSB_PLURALS_QM}
  DEPENDS ${MUSB_PLURALS_TS} Qt6::lrelease VERBATIM)
qt_add_resources(musb_ui musb_ui_plurals PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${MUSB_PLURALS_QM})
