# Build speed on a 2-core machine with no compiler cache (issue 18): every library parses its
# heavy headers (Qt, Eigen, Boost.Geometry) once, as a precompiled header, instead of once per
# source, and the tests share two precompiled headers (with and without Widgets). On in the
# presets and in .ci/build; a plain `cmake -B build` leaves it off.
#
# No unity (jumbo) builds: 25 file-scope helpers (qs, hhmm, kMargin, …) share a name with one in
# another source of the same library, so batching sources would need renames across the tree for
# a gain the precompiled headers already take most of.

option(MUSB_PCH "Precompile each layer's heavy headers" OFF)

# The planner's vocabulary (Eigen, Boost.Geometry's models) and the standard library.
set(MUSB_PCH_PLANNER <algorithm> <cmath> <functional> <limits> <memory> <optional> <string>
    <vector> <model/types.h>)
# The document layer and everything above it: the Qt classes most sources use, named one by one.
# Not the umbrellas (<QtCore/QtCore>, <QtGui/QtGui>): their precompiled header was 420 MB, and
# loading it cost more than it saved (planrenderer.cpp 4.9 s with it, 3.6 s with this list; an
# undo command 3.7 s and 1.7 s). Only headers that seldom change go in (types.h holds typedefs),
# so that an edit to the model does not invalidate every object.
set(MUSB_PCH_QT <QByteArray> <QCoreApplication> <QDateTime> <QDir> <QElapsedTimer> <QFile>
    <QFileInfo> <QHash> <QJsonArray> <QJsonDocument> <QJsonObject> <QJsonValue> <QList> <QLocale>
    <QMap> <QObject> <QPointF> <QRectF> <QRegularExpression> <QSaveFile> <QSet> <QString>
    <QStringList> <QTimer> <QVariant>
    <QBrush> <QColor> <QFont> <QFontMetricsF> <QImage> <QPainter> <QPainterPath> <QPen>
    <QPolygonF> <QTransform> <QUndoCommand> <QUndoStack>
    ${MUSB_PCH_PLANNER})
# The studio's widgets, for ui/ and its tests.
set(MUSB_PCH_WIDGETS <QAction> <QApplication> <QCheckBox> <QComboBox> <QDialog> <QDialogButtonBox>
    <QDockWidget> <QFormLayout> <QGraphicsItem> <QGraphicsScene> <QGraphicsView> <QHBoxLayout>
    <QHeaderView> <QLabel> <QLineEdit> <QMainWindow> <QMenu> <QMenuBar> <QMessageBox>
    <QPushButton> <QSpinBox> <QTableWidget> <QToolButton> <QVBoxLayout> <QWidget>)

# musb_build_speed(TARGET PCH header…): a library's precompiled header.
function(musb_build_speed target)
  cmake_parse_arguments(A "" "" "PCH" ${ARGN})
  if(MUSB_PCH AND A_PCH)
    target_precompile_headers(${target} PRIVATE ${A_PCH})
  endif()
endfunction()
