# The leak check of every `musb` subcommand (run-musb-leaks.sh), in the AddressSanitizer build.
if(MUSB_SANITIZE MATCHES "address")
  add_test(NAME musb-leaks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-musb-leaks.sh $<TARGET_FILE:musb>)
  set_tests_properties(musb-leaks PROPERTIES LABELS leaks TIMEOUT 900)
endif()
