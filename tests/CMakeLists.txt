# One Qt Test executable per unit, mirroring the source tree.
set(MUSB_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MUSB_FLOORPLANS ${PROJECT_SOURCE_DIR}/floorplans)

function(musb_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    MUSB_TEST_DATA="${MUSB_TEST_DATA}" MUSB_FLOORPLANS="${MUSB_FLOORPLANS}"
    MUSB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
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
