# The care home's database (SPEC §8): homes, residents, detections, the learned behaviour and the
# plan history in SQLite or PostgreSQL through Qt SQL (QtCore/Sql, never Widgets).
file(GLOB MUSB_STORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_store STATIC ${MUSB_STORE_SOURCES})
target_include_directories(musb_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_store PUBLIC musb_document Qt6::Core Qt6::Sql)
musb_build_speed(musb_store PCH ${MUSB_PCH_QT} <QSqlDatabase> <QSqlError> <QSqlQuery>)

# The schema scripts ship inside the library as :/musb/store/schema/vN.sql. Qt links a static
# library's resources as an object file, so they need no Q_INIT_RESOURCE; a new vN.sql needs no
# CMake edit (re-run cmake, the glob is CONFIGURE_DEPENDS).
file(GLOB MUSB_STORE_SCHEMA CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/schema/v*.sql)
qt_add_resources(musb_store musb_store_schema PREFIX /musb/store FILES ${MUSB_STORE_SCHEMA})
