# The `musb` command's tests: each drives the real binary with QProcess (helpers in musbprocess.h).
# One folder per subcommand; append one add_subdirectory line per unit.
add_subdirectory(cli)
add_subdirectory(validate)
add_subdirectory(plan)
add_subdirectory(inspect)
add_subdirectory(bench)
add_subdirectory(db)
add_subdirectory(simulate)
add_subdirectory(experiment)
add_subdirectory(schedule)
