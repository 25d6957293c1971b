# Stock roslibjs (1.4.1 and the current 2.x) against `musb robot-sim`: installed from npm into the
# build tree at test time; skipped (never passed) when node, npm or the package cannot be had.
foreach(version 1.4.1 2)
  add_test(NAME roslibjs-${version}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-roslibjs.sh ${version} ${CMAKE_CURRENT_BINARY_DIR}/roslib-${version}
                   $<TARGET_FILE:musb> ${MUSB_FLOORPLANS}/default-home.json ${CMAKE_CURRENT_SOURCE_DIR}/roslibclient.mjs)
  set_tests_properties(roslibjs-${version} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS roslibjs)
endforeach()
