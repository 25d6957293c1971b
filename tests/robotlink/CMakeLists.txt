# The robot link's tests: loopback, real sockets, no mocks of the link.
add_subdirectory(rosbridgemessage)
add_subdirectory(rosbridgelink)
add_subdirectory(robotsim)
add_subdirectory(dispatch)
add_subdirectory(livesimulation)
add_subdirectory(conformance)
add_subdirectory(nav2goals)
add_subdirectory(roslibjs)
