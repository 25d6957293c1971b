# The robot panel against the simulated robot over loopback (added outside the layer's guard: hence its own).
if(TARGET musb_ui)
  musb_add_test(tst_robotpanel SOURCES tst_robotpanel.cpp LIBS musb_ui TIMEOUT 400)
  musb_add_test(tst_robotpanelbench SOURCES tst_robotpanelbench.cpp LIBS musb_ui TIMEOUT 400)
  if(MUSB_SANITIZE) # the pose flood measures latency and memory: skipped under sanitizers
    target_compile_definitions(tst_robotpanel PRIVATE MUSB_SANITIZED=1)
  endif()
endif()
