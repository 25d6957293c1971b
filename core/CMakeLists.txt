# The layers below the front-ends, lowest first; each is a library that links only the ones below
# it (docs/architecture.md; the ctest `layers` fails when a source includes a higher layer):
#   model       the home, the floor, geometry, validation, dates             (no Qt)
#   planning    likelihoods, priority, the MDP, musb-belief                    (no Qt)
#   simulation  the simulated world, residents, robot, strategies, experiment  (no Qt)
#   document    home files, the map underlay, plans as JSON                    (QtCore/Gui)
#   editing     the editable home: document verbs and undo commands           (QtCore/Gui)
#   rendering   the plan, charts and plots painted with QPainter; one palette  (QtGui/Svg)
#   store, calendar, robotlink: the database, iCalendar/CSV, rosbridge
if(MUSB_FUZZ)
  add_compile_options(${MUSB_FUZZ_COMPILE_OPTIONS}) # coverage for the fuzz harnesses
endif()
include(MusbLayers)
add_subdirectory(model)
add_subdirectory(planning)
add_subdirectory(simulation)
add_subdirectory(document)
add_subdirectory(editing)
add_subdirectory(rendering)
add_subdirectory(store)
add_subdirectory(calendar)
add_subdirectory(robotlink)
