# The robot link: rosbridge v2 over WebSockets (client, follower, simulated robot). QtNetwork and
# QtWebSockets, never Widgets.
musb_core_library(musb_robotlink QT LINKS musb_document musb_simulation musb_store Qt6::Network Qt6::WebSockets
  PCH <QTcpServer> <QTcpSocket> <QWebSocket> <QWebSocketServer>)
