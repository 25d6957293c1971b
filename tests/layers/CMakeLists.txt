# The layers' contract (cmake/CheckLayers.cmake): the tree as it is passes, and a tree whose
# planner includes a document header and Qt, and whose document layer includes a widget, fails
# with one line naming each of the three.
set(musb_widgets_dir "")
if(TARGET Qt6::Widgets)
  get_target_property(musb_widgets_dirs Qt6::Widgets INTERFACE_INCLUDE_DIRECTORIES)
  foreach(d IN LISTS musb_widgets_dirs)
    if(d MATCHES "QtWidgets$")
      set(musb_widgets_dir ${d})
    endif()
  endforeach()
endif()
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DWIDGETS_DIR=${musb_widgets_dir} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers PROPERTIES PASS_REGULAR_EXPRESSION "every include at or below its layer")
add_test(NAME layers_refuses_upward_includes COMMAND ${CMAKE_COMMAND}
         -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/violation -DWIDGETS_DIR=${musb_widgets_dir}
         -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers_refuses_upward_includes PROPERTIES WILL_FAIL TRUE)
# The same run must name each fault: the planner's document include, its Qt include, the widget.
add_test(NAME layers_names_each_fault COMMAND ${CMAKE_COMMAND}
         -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/violation -DWIDGETS_DIR=${musb_widgets_dir}
         -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers_names_each_fault PROPERTIES PASS_REGULAR_EXPRESSION
  "core/planning/reachesup.cpp: planning may not include document[^\n]*\ncore/planning/reachesup.cpp: planning is plain C\\+\\+: no Qt header \\(<QString>\\)"
  FAIL_REGULAR_EXPRESSION "fine.h")
