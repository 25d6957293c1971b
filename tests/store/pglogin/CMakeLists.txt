# A wrong password (or an unreachable server) in MUSB_TEST_PG_URL fails the PostgreSQL half.
add_test(NAME store_postgresql_login_fails
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run-pg-login-test.sh $<TARGET_FILE:tst_storeschema>)
set_tests_properties(store_postgresql_login_fails PROPERTIES TIMEOUT 60)
