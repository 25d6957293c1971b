# The home model: residents, schedules, regions and doorways, the floor's graph and geometry,
# validation, dates. No Qt: it could run on the robot.
musb_core_library(musb_model LINKS Eigen3::Eigen Boost::headers)
target_compile_definitions(musb_model PUBLIC EIGEN_NO_AUTOMATIC_RESIZING)
