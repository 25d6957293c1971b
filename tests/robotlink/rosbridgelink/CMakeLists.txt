musb_add_test(tst_rosbridgelink SOURCES tst_rosbridgelink.cpp LIBS musb_robotlink TIMEOUT 300)
# The pose flood measures event-loop latency and resident memory: it skips itself under sanitizers
# (an instrumented build is slower, and ASan's quarantine keeps freed memory resident by design).
if(MUSB_SANITIZE)
  target_compile_definitions(tst_rosbridgelink PRIVATE MUSB_SANITIZED=1)
endif()
