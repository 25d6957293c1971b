# A store test runs twice: `NAME` tests SQLite (MUSB_STORE_BACKEND=sqlite) and `NAME_postgresql`
# tests PostgreSQL — reported as skipped (exit code 77) when MUSB_TEST_PG_URL is not set, never as
# passed, and failed when it is set but the server cannot be reached or refuses the login (see
# .ci/postgres; tests/store/pglogin checks it).
function(musb_store_test_halves name)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;MUSB_STORE_BACKEND=sqlite")
  add_test(NAME ${name}_postgresql COMMAND ${name})
  set_tests_properties(${name}_postgresql PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;MUSB_STORE_BACKEND=postgresql" SKIP_RETURN_CODE 77)
  get_test_property(${name} TIMEOUT timeout)
  if(timeout)
    set_tests_properties(${name}_postgresql PROPERTIES TIMEOUT ${timeout})
  endif()
endfunction()
