# The care home's database (SPEC §8): homes, residents, detections, the learned behaviour and the
# plan history in SQLite or PostgreSQL through Qt SQL (QtCore/Sql, never Widgets).
musb_core_library(musb_store QT LINKS musb_document Qt6::Sql PCH <QSqlDatabase> <QSqlError> <QSqlQuery>)

# The schema scripts ship inside the library as :/musb/store/schema/vN.sql. Qt links a static
# library's resources as an object file, so they need no Q_INIT_RESOURCE; a new vN.sql needs no
# CMake edit (re-run cmake, the glob is CONFIGURE_DEPENDS).
file(GLOB MUSB_STORE_SCHEMA CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/schema/v*.sql)
qt_add_resources(musb_store musb_store_schema PREFIX /musb/store FILES ${MUSB_STORE_SCHEMA})
