# The planner (no Qt) and, beside it, the document layer (QtCore/Gui, never Widgets).
if(MUSB_FUZZ)
  add_compile_options(${MUSB_FUZZ_COMPILE_OPTIONS}) # coverage for the fuzz harnesses
endif()
add_subdirectory(planner)
add_subdirectory(document)
add_subdirectory(command)
add_subdirectory(robotlink)
add_subdirectory(store)
add_subdirectory(calendar)
