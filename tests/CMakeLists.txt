# One Qt Test executable per unit, mirroring the source tree.
set(MUSB_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MUSB_FLOORPLANS ${PROJECT_SOURCE_DIR}/floorplans)

# The checkout's absolute paths (MUSB_TEST_DATA, MUSB_FLOORPLANS, MUSB_BINARY_DIR) are defined
# only for the sources that use them, directly or through a header of their folder or tests/*/,
# so that every other object is the same in each checkout and a compiler cache shares it.
function(musb_test_paths)
  foreach(src ${ARGN})
    get_filename_component(path ${src} ABSOLUTE)
    get_filename_component(dir ${path} DIRECTORY)
    set(files ${path})
    file(STRINGS ${path} includes REGEX "^#include \"")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      foreach(candidate ${dir}/${header} ${dir}/../${header} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/${header})
        if(EXISTS ${candidate})
          list(APPEND files ${candidate})
        endif()
      endforeach()
    endforeach()
    set(uses OFF)
    foreach(file ${files})
      file(STRINGS ${file} hits REGEX "MUSB_(TEST_DATA|FLOORPLANS|BINARY_DIR)")
      if(hits)
        set(uses ON)
      endif()
    endforeach()
    if(uses)
      set_property(SOURCE ${path} APPEND PROPERTY COMPILE_DEFINITIONS
        MUSB_TEST_DATA="${MUSB_TEST_DATA}" MUSB_FLOORPLANS="${MUSB_FLOORPLANS}"
        MUSB_BINARY_DIR="${PROJECT_BINARY_DIR}")
    endif()
  endforeach()
endfunction()

# Qt6::Test defines QT_TESTCASE_BUILDDIR and QT_TESTCASE_SOURCEDIR as each test's own folders, for
# QFINDTESTDATA, which no test uses (they name their data through MUSB_TEST_DATA). clang refuses a
# precompiled header built with other macro values, and the paths would differ between checkouts
# for a compiler cache; so every test gets the same two.
get_target_property(musb_qttest_defs Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER musb_qttest_defs EXCLUDE REGEX "^QT_TESTCASE_(BUILD|SOURCE)DIR=")
list(APPEND musb_qttest_defs QT_TESTCASE_BUILDDIR="." QT_TESTCASE_SOURCEDIR=".")
set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${musb_qttest_defs}")

# Two precompiled headers serve every test: one with Widgets (tests of ui/), one without. A test
# reuses one only if it is compiled with the same macros, so each test links the whole core
# (musb_command) and the ui tests musb_ui as well: static libraries add only what is used.
if(MUSB_PCH)
  # CONFIGURE writes only when the text differs, so a re-configure does not rebuild the carriers.
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pchcarrier.cpp CONTENT "// Carries the tests' precompiled header.\n")
  add_library(musb_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pchcarrier.cpp)
  target_link_libraries(musb_test_pch PRIVATE musb_command Qt6::Test)
  target_precompile_headers(musb_test_pch PRIVATE <QTest> <QSignalSpy> ${MUSB_PCH_QT})
  if(TARGET musb_ui)
    add_library(musb_test_pch_ui OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pchcarrier.cpp)
    target_link_libraries(musb_test_pch_ui PRIVATE musb_ui musb_command Qt6::Test)
    target_precompile_headers(musb_test_pch_ui PRIVATE <QTest> <QSignalSpy> ${MUSB_PCH_QT} ${MUSB_PCH_WIDGETS})
  endif()
endif()

# musb_test_speed(TARGET LIBS…): the precompiled header that fits the libraries a test links.
function(musb_test_speed target)
  if(NOT MUSB_PCH)
    return()
  endif()
  if(musb_ui IN_LIST ARGN)
    target_link_libraries(${target} PRIVATE musb_ui musb_command Qt6::Test)
    target_precompile_headers(${target} REUSE_FROM musb_test_pch_ui)
  else()
    target_link_libraries(${target} PRIVATE musb_command Qt6::Test)
    target_precompile_headers(${target} REUSE_FROM musb_test_pch)
  endif()
endfunction()

function(musb_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Qt6::Test)
  musb_test_speed(${name} ${T_LIBS})
  musb_test_paths(${T_SOURCES})
  add_test(NAME ${name} COMMAND ${name})
  # A home folder of its own: QStandardPaths' test mode puts every test's data under ~/.qttest, so
  # tests run in parallel would share the studio's default database and refuse each other's saves.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name}.home)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;HOME=${CMAKE_CURRENT_BINARY_DIR}/${name}.home")
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

file(GLOB MUSB_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${MUSB_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
