# The planner (no Qt) and, beside it, the document layer (QtCore/Gui, never Widgets).
add_subdirectory(planner)
add_subdirectory(document)
add_subdirectory(command)
add_subdirectory(robotlink)
add_subdirectory(store)
