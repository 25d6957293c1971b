# The limits of SPEC §9 and numbers that are not numbers (issue #8): through the loader and
# validator, and through `musb validate` / `musb plan`.
musb_add_test(tst_homelimits SOURCES tst_homelimits.cpp LIBS musb_editing musb_rendering TIMEOUT 300)
musb_add_test(tst_commandlimits SOURCES tst_commandlimits.cpp LIBS musb_editing musb_rendering TIMEOUT 600)
add_dependencies(tst_commandlimits musb)
musb_add_test(tst_fuzzregressions SOURCES tst_fuzzregressions.cpp LIBS musb_robotlink)
target_compile_definitions(tst_fuzzregressions PRIVATE MUSB_FUZZ_CORPORA="${PROJECT_SOURCE_DIR}/tests/fuzz")
# Not a test: `fullday_bench` times a 24-hour plan (issue #8: under 200 ms) and prints the figures.
add_executable(fullday_bench fulldaybench.cpp)
target_link_libraries(fullday_bench PRIVATE musb_editing musb_rendering)
target_compile_definitions(fullday_bench PRIVATE MUSB_FLOORPLANS="${PROJECT_SOURCE_DIR}/floorplans")
musb_add_test(tst_maplimits SOURCES tst_maplimits.cpp LIBS musb_editing musb_rendering)
