# One folder per planner unit; append one add_subdirectory line per unit.
add_subdirectory(floor)
add_subdirectory(validation)
