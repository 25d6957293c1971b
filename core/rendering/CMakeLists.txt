# What is painted with QPainter, for the studio's exports and `musb` alike: the plan over the
# floor, the plots and charts, a simulated run; one palette (painting.h). QtGui/Svg, never Widgets.
musb_core_library(musb_rendering QT LINKS musb_document musb_simulation Qt6::Svg)
