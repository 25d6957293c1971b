# The Debian package (cpack -G DEB): built, extracted with dpkg -x, run from the extracted files.
add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-package-test.sh ${PROJECT_BINARY_DIR}
                              ${CMAKE_INSTALL_PREFIX})
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 900 RUN_SERIAL TRUE)
