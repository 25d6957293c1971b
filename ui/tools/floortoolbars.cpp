#include "floortoolbars.h"

#include "canvas/floorscene.h"
#include "canvas/snapper.h"
#include "editorcontext.h"

#include "editing/editordocument.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMainWindow>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolBar>

#include <algorithm>

namespace musb::ui {

FloorToolBars::FloorToolBars(QMainWindow *window, doc::EditorDocument *document, FloorScene *scene, Snapper *snapper,
                             ToolSettings *settings, QAction *openUnderlay, QAction *removeUnderlay)
    : QObject(window)
    , m_doc(document)
    , m_scene(scene)
    , m_snapper(snapper)
    , m_settings(settings)
    , m_openUnderlay(openUnderlay)
    , m_removeUnderlay(removeUnderlay)
{
    QToolBar *snap = window->addToolBar(tr("Snapping"));
    snap->setObjectName(QStringLiteral("SnappingToolBar"));
    auto toggle = [&](const QString &icon, const QString &text, bool on, auto setter) {
        QAction *a = snap->addAction(QIcon(icon), text);
        a->setCheckable(true);
        a->setChecked(on);
        connect(a, &QAction::toggled, m_snapper, setter);
        return a;
    };
    m_snapAction = toggle(QStringLiteral(":/icons/snap.svg"), tr("Snapping (hold Ctrl to invert)"), m_snapper->isEnabled(), &Snapper::setEnabled);
    m_snapAction->setShortcut(QKeySequence(Qt::Key_N));
    toggle(QStringLiteral(":/icons/snap-grid.svg"), tr("Snap to grid"), m_snapper->gridEnabled(), &Snapper::setGridEnabled);
    toggle(QStringLiteral(":/icons/snap-vertex.svg"), tr("Snap to vertices"), m_snapper->vertexEnabled(), &Snapper::setVertexEnabled);
    toggle(QStringLiteral(":/icons/snap-edge.svg"), tr("Snap to edges"), m_snapper->edgeEnabled(), &Snapper::setEdgeEnabled);
    m_gridSize = new QDoubleSpinBox;
    m_gridSize->setRange(0.01, 10);
    m_gridSize->setDecimals(2);
    m_gridSize->setSingleStep(0.05);
    m_gridSize->setSuffix(tr(" m"));
    m_gridSize->setValue(m_snapper->gridSize());
    m_gridSize->setToolTip(tr("Grid size"));
    connect(m_gridSize, &QDoubleSpinBox::valueChanged, m_snapper, &Snapper::setGridSize);
    snap->addWidget(m_gridSize);

    QToolBar *room = window->addToolBar(tr("New features"));
    room->setObjectName(QStringLiteral("FeatureToolBar"));
    room->addWidget(new QLabel(tr(" New room: ")));
    m_classCombo = new QComboBox;
    m_classCombo->setToolTip(tr("The class of the rooms you draw"));
    connect(m_classCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_settings->newRoomClass = m_classCombo->currentData().toString(); });
    room->addWidget(m_classCombo);
    room->addWidget(new QLabel(tr(" Doorway: ")));
    m_doorWidth = new QDoubleSpinBox;
    m_doorWidth->setRange(0.3, 5);
    m_doorWidth->setDecimals(2);
    m_doorWidth->setSingleStep(0.1);
    m_doorWidth->setSuffix(tr(" m"));
    m_doorWidth->setValue(m_settings->doorWidth);
    m_doorWidth->setToolTip(tr("Width of a doorway placed with a click"));
    connect(m_doorWidth, &QDoubleSpinBox::valueChanged, this, [this](double w) { m_settings->doorWidth = w; });
    room->addWidget(m_doorWidth);

    QToolBar *underlay = window->addToolBar(tr("Map underlay"));
    underlay->setObjectName(QStringLiteral("UnderlayToolBar"));
    underlay->addAction(QIcon(QStringLiteral(":/icons/underlay.svg")), tr("Open map underlay…"), this, &FloorToolBars::underlayOpenRequested);
    underlay->addWidget(new QLabel(tr(" Opacity ")));
    m_underlayOpacity = new QSlider(Qt::Horizontal);
    m_underlayOpacity->setRange(0, 100);
    m_underlayOpacity->setValue(60);
    m_underlayOpacity->setMaximumWidth(110);
    connect(m_underlayOpacity, &QSlider::valueChanged, this, [this](int v) { m_scene->setUnderlayOpacity(v / 100.0); });
    underlay->addWidget(m_underlayOpacity);
    m_underlayLock = new QCheckBox(tr("Lock"));
    m_underlayLock->setToolTip(tr("A locked underlay cannot be replaced, removed or faded by accident"));
    connect(m_underlayLock, &QCheckBox::toggled, this, [this](bool locked) {
        m_underlayOpacity->setEnabled(!locked);
        m_openUnderlay->setEnabled(!locked);
        m_removeUnderlay->setEnabled(!locked && m_scene->hasUnderlay());
    });
    underlay->addWidget(m_underlayLock);
}

void FloorToolBars::refreshClassCombo()
{
    const QString keep = m_settings->newRoomClass;
    QSignalBlocker block(m_classCombo);
    m_classCombo->clear();
    for (const musb::RoomClass &c : m_doc->home().classes)
        m_classCombo->addItem(QString::fromStdString(c.name.empty() ? c.id : c.name), QString::fromStdString(c.id));
    int index = m_classCombo->findData(keep);
    if (index < 0)
        index = std::max(0, m_classCombo->findData(QStringLiteral("common")));
    m_classCombo->setCurrentIndex(index);
    m_settings->newRoomClass = m_classCombo->currentData().toString();
}

void FloorToolBars::syncGridSize()
{
    if (m_gridSize->value() != m_snapper->gridSize())
        m_gridSize->setValue(m_snapper->gridSize());
}

void FloorToolBars::syncDoorWidth()
{
    m_doorWidth->setValue(m_settings->doorWidth);
}

void FloorToolBars::setUnderlay(const doc::NavMap *map)
{
    m_removeUnderlay->setEnabled(map && !m_underlayLock->isChecked());
}

} // namespace musb::ui
