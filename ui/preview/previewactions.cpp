#include "previewactions.h"

#include "heatmap.h"
#include "previewcontroller.h"
#include "previewoverlay.h"
#include "previewexport.h"
#include "timebar.h"

#include "editing/editordocument.h"
#include "document/qtstring.h"
#include "planning/plannerregistry.h"
#include "planning/searchplanner.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QPrintDialog>
#include <QPrinter>
#include <QSettings>
#include <QSignalBlocker>
#include <QToolBar>

#include <algorithm>

namespace musb::ui {

namespace {
constexpr HeatMode kModes[] = {HeatMode::Reward,    HeatMode::Combined, HeatMode::Schedule,     HeatMode::LastKnown,
                               HeatMode::Learned,   HeatMode::Environment, HeatMode::Availability};

/// Shows `value` as chosen in a menu's action group and in the toolbar's combo box that mirrors
/// it (by their data), without the combo box announcing a change.
void showChosen(QActionGroup *group, QComboBox *combo, int value)
{
    for (QAction *a : group->actions())
        a->setChecked(a->data().toInt() == value);
    const QSignalBlocker block(combo);
    combo->setCurrentIndex(combo->findData(value));
}
}

PreviewActions::PreviewActions(PreviewController *controller, PreviewOverlay *overlay, TimeBar *timeBar, QWidget *window)
    : QObject(window)
    , m_controller(controller)
    , m_overlay(overlay)
    , m_window(window)
    , m_menu(new QMenu(tr("&Preview"), window))
    , m_toolBar(new QToolBar(tr("Preview"), window))
    , m_show(new QAction(tr("&Show the plan on the floor"), this))
    , m_modes(new QActionGroup(this))
    , m_modeCombo(new QComboBox)
    , m_residentCombo(new QComboBox)
    , m_planners(new QActionGroup(this))
    , m_plannerCombo(new QComboBox)
{
    m_toolBar->setObjectName(QStringLiteral("PreviewToolBar"));
    m_show->setCheckable(true);
    m_show->setChecked(overlay->isShown());
    m_show->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_H));
    m_show->setToolTip(tr("Show or hide the heatmap, the planned path and the legend"));
    connect(m_show, &QAction::toggled, overlay, &PreviewOverlay::setShown);
    m_menu->addAction(m_show);

    QMenu *heat = m_menu->addMenu(tr("&Heatmap"));
    for (HeatMode mode : kModes) {
        QAction *a = heat->addAction(Heatmap::modeName(mode));
        a->setToolTip(Heatmap::modeDetail(mode));
        a->setCheckable(true);
        a->setChecked(mode == overlay->mode());
        a->setData(int(mode));
        m_modes->addAction(a);
        m_modeCombo->addItem(Heatmap::modeName(mode), int(mode));
        m_modeCombo->setItemData(m_modeCombo->count() - 1, Heatmap::modeDetail(mode), Qt::ToolTipRole);
        connect(a, &QAction::triggered, this, [this, mode] { syncMode(int(mode)); });
    }
    connect(m_modeCombo, &QComboBox::currentIndexChanged, this,
            [this] { syncMode(m_modeCombo->currentData().toInt()); });
    m_modeCombo->setToolTip(tr("What the rooms are coloured by (red high, white low)"));
    m_residentCombo->setToolTip(tr("Whose likelihood the heatmap shows"));
    m_residentCombo->setEnabled(false);
    connect(m_residentCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_overlay->setResident(m_residentCombo->currentData().toInt()); });

    // SPEC §13: the preview says which planner it shows, and the user may switch.
    QMenu *plannerMenu = m_menu->addMenu(tr("P&lanner"));
    m_plannerCombo->setObjectName(QStringLiteral("PlannerCombo"));
    for (const PlannerInfo &p : planners::all()) {
        if (!p.plansForRobot)
            continue; // the walks and the oracle exist only in simulation
        const PlannerId kind = p.id;
        const QString detail = kind == PlannerId::MusbBelief
                                   ? tr("This project's planner: it remembers where the robot looked in vain and where "
                                        "residents were just seen")
                               : kind == PlannerId::Musb ? tr("The paper's M-USB, literal, for comparison")
                                                         : qs(p.summary);
        const QString name = qs(p.name);
        QAction *a = plannerMenu->addAction(name);
        a->setToolTip(detail);
        a->setCheckable(true);
        a->setChecked(kind == controller->planner());
        a->setData(int(kind));
        m_planners->addAction(a);
        m_plannerCombo->addItem(name, int(kind));
        m_plannerCombo->setItemData(m_plannerCombo->count() - 1, detail, Qt::ToolTipRole);
        connect(a, &QAction::triggered, this, [controller, kind] { controller->setPlanner(kind); });
    }
    m_plannerCombo->setCurrentIndex(m_plannerCombo->findData(int(controller->planner())));
    m_plannerCombo->setToolTip(tr("Which planner the preview shows: musb-belief (this project's) or musb (the paper's)"));
    connect(m_plannerCombo, &QComboBox::currentIndexChanged, this,
            [this] { m_controller->setPlanner(PlannerId(m_plannerCombo->currentData().toInt())); });
    connect(controller, &PreviewController::plannerChanged, this, &PreviewActions::syncPlanner);

    m_menu->addSeparator();
    QAction *play = m_menu->addAction(tr("&Play / pause"), timeBar, &TimeBar::togglePlaying);
    play->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    QAction *follow = m_menu->addAction(tr("&Follow the robot's level"));
    follow->setObjectName(QStringLiteral("followLevel"));
    follow->setToolTip(tr("On several floors: scrubbing, playing or a click in the timeline shows the level the robot is on"));
    follow->setCheckable(true);
    follow->setChecked(overlay->follows());
    connect(follow, &QAction::toggled, overlay, &PreviewOverlay::setFollow);
    m_menu->addSeparator();
    QAction *exportImage = m_menu->addAction(tr("&Export image (PNG, SVG, PDF)…"), this, &PreviewActions::exportPreview);
    exportImage->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    QAction *print = m_menu->addAction(tr("P&rint…"), this, &PreviewActions::printPreview);
    print->setShortcut(QKeySequence::Print);

    m_toolBar->addAction(m_show);
    m_toolBar->addWidget(new QLabel(tr(" Planner: ")));
    m_toolBar->addWidget(m_plannerCombo);
    m_toolBar->addWidget(new QLabel(tr(" Heatmap: ")));
    m_toolBar->addWidget(m_modeCombo);
    m_toolBar->addWidget(m_residentCombo);
    m_toolBar->addAction(play);
    m_toolBar->addAction(exportImage);

    connect(controller->document(), &doc::EditorDocument::changed, this, &PreviewActions::refillResidents);
    refillResidents();
}

void PreviewActions::syncMode(int mode)
{
    const HeatMode m = HeatMode(mode);
    showChosen(m_modes, m_modeCombo, mode);
    m_residentCombo->setEnabled(Heatmap::needsResident(m));
    m_overlay->setMode(m);
}

void PreviewActions::syncPlanner(PlannerId kind)
{
    showChosen(m_planners, m_plannerCombo, int(kind));
}

void PreviewActions::refillResidents()
{
    const QSignalBlocker block(m_residentCombo);
    const int keep = m_residentCombo->currentData().toInt();
    m_residentCombo->clear();
    m_residentCombo->addItem(tr("first to find"), -1);
    const Home &home = m_controller->document()->home();
    for (size_t i = 0; i < home.residents.size(); ++i)
        m_residentCombo->addItem(QString::fromStdString(home.residents[i].name.empty() ? home.residents[i].id
                                                                                        : home.residents[i].name),
                                 int(i));
    m_residentCombo->setCurrentIndex(std::max(0, m_residentCombo->findData(keep)));
}

void PreviewActions::exportPreview()
{
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->plan) {
        emit failed(tr("Nothing to export"), tr("Choose the residents to find in the Search panel first."));
        return;
    }
    QSettings settings;
    const QString path = QFileDialog::getSaveFileName(m_window, tr("Export the preview"),
                                                      QDir(settings.value(QStringLiteral("lastDir")).toString()).filePath(QStringLiteral("plan.png")),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastDir"), QFileInfo(path).absolutePath());
    QString error;
    if (!PreviewExport::write(*s, m_controller->time(), path, PreviewExport::formatOf(path), &error,
                              &m_overlay->heat()))
        emit failed(tr("Cannot export %1").arg(QFileInfo(path).fileName()), error);
    else
        emit message(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void PreviewActions::printPreview()
{
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->plan) {
        emit failed(tr("Nothing to print"), tr("Choose the residents to find in the Search panel first."));
        return;
    }
    QPrinter printer(QPrinter::HighResolution);
    printer.setPageOrientation(QPageLayout::Landscape);
    QPrintDialog dialog(&printer, m_window);
    if (dialog.exec() == QDialog::Accepted && !PreviewExport::print(*s, m_controller->time(), printer, &m_overlay->heat()))
        emit failed(tr("Cannot print"), tr("The printer could not be opened."));
}

} // namespace musb::ui
