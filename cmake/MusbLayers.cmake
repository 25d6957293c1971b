# musb_core_library(NAME [QT] LINKS lib…): one layer of core/ as a static library over the .cpp
# files of its folder. Without QT the layer is plain C++: it links no Qt, so a Qt header is not
# even on its include path, and QT_NO_KEYWORDS keeps Qt's macros out of a header it shares.
function(musb_core_library name)
  cmake_parse_arguments(A "QT" "" "LINKS;PCH" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${name} PUBLIC ${A_LINKS})
  if(NOT A_QT)
    set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    target_compile_definitions(${name} PRIVATE QT_NO_KEYWORDS)
    musb_build_speed(${name} PCH ${MUSB_PCH_PLANNER} ${A_PCH})
  else()
    musb_build_speed(${name} PCH ${MUSB_PCH_QT} ${A_PCH})
  endif()
endfunction()
