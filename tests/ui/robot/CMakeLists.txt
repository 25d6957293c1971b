# The robot panel against the simulated robot over loopback (added outside the layer's guard: hence its own).
if(TARGET musb_ui)
  musb_add_test(tst_robotpanel SOURCES tst_robotpanel.cpp LIBS musb_ui TIMEOUT 400)
  musb_add_test(tst_robotpanelbench SOURCES tst_robotpanelbench.cpp LIBS musb_ui TIMEOUT 400)
  if(MUSB_SANITIZE) # the pose flood measures latency and memory: skipped under sanitizers
    target_compile_definitions(tst_robotpanel PRIVATE MUSB_SANITIZED=1)
  endif()
endif()
# The studio with a home from PostgreSQL, searched for by `musb robot-sim`: skipped (77) without a
# server (MUSB_TEST_PG_URL, .ci/postgres), never passed.
if(TARGET musb_ui)
  musb_add_test(tst_studiorobot_postgresql SOURCES tst_studiorobot.cpp LIBS musb_ui TIMEOUT 500)
  set_tests_properties(tst_studiorobot_postgresql PROPERTIES SKIP_RETURN_CODE 77)
  add_dependencies(tst_studiorobot_postgresql musb)
endif()
