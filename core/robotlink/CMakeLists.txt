# The robot link: rosbridge v2 over WebSockets (client, follower, simulated robot). QtNetwork and
# QtWebSockets, never Widgets.
file(GLOB MUSB_ROBOTLINK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(musb_robotlink STATIC ${MUSB_ROBOTLINK_SOURCES})
target_include_directories(musb_robotlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(musb_robotlink PUBLIC musb_document musb_store Qt6::Core Qt6::Network Qt6::WebSockets)
musb_build_speed(musb_robotlink PCH ${MUSB_PCH_QT} <QTcpServer> <QTcpSocket> <QWebSocket> <QWebSocketServer>)
