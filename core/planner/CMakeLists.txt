# The planner library: floor model, likelihoods, MDP, simulation. No Qt — it could run on the robot.
file(GLOB MUSB_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_planner STATIC ${MUSB_PLANNER_SOURCES})
target_include_directories(musb_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_planner PUBLIC Eigen3::Eigen Boost::headers)
target_compile_definitions(musb_planner PUBLIC EIGEN_NO_AUTOMATIC_RESIZING)
set_target_properties(musb_planner PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
# Qt stays out of the planner: a Qt header reachable from here is a build error.
target_compile_definitions(musb_planner PRIVATE QT_NO_KEYWORDS MUSB_PLANNER_NO_QT)
musb_build_speed(musb_planner PCH ${MUSB_PCH_PLANNER})
