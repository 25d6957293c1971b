# The store's tests (SPEC §8, issue 4). Tests that need PostgreSQL read MUSB_TEST_PG_URL (set by
# .ci/postgres) and are skipped, never passed, without it.
add_subdirectory(homes)
add_subdirectory(schema)
add_subdirectory(personal)
add_subdirectory(processes)
add_subdirectory(bench)
add_subdirectory(homeloader)
add_subdirectory(pglogin)
