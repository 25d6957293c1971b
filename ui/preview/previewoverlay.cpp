#include "previewoverlay.h"
#include "document/issuetranslation.h"

#include "heatlegend.h"
#include "previewcontroller.h"
#include "trajectoryitem.h"

#include "canvas/floorscene.h"
#include "planning/planstep.h"

#include <QEvent>
#include <QGraphicsView>

#include <cmath>

namespace musb::ui {

PreviewOverlay::PreviewOverlay(PreviewController *controller, FloorScene *scene, QGraphicsView *view, QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_scene(scene)
    , m_view(view)
    , m_trajectory(new TrajectoryItem)
    , m_legend(new HeatLegend)
{
    m_scene->addItem(m_trajectory);
    connect(controller, &PreviewController::snapshotChanged, this, &PreviewOverlay::onSnapshot);
    connect(controller, &PreviewController::timeChanged, this, &PreviewOverlay::onTime);
    connect(controller, &PreviewController::planningStarted, this, [this] { m_legend->setNote(note()); });
    m_trajectory->setLevel(m_scene->currentLevel());
    connect(scene, &FloorScene::currentLevelChanged, this, [this](int level) { m_trajectory->setLevel(level); });
    onSnapshot();
}

PreviewOverlay::~PreviewOverlay()
{
    if (m_scene) // else the scene has deleted its items, the trajectory among them
        delete m_trajectory;
    if (!m_legend->parent()) // not placed in a window: ours
        delete m_legend;
}

void PreviewOverlay::setPixelsPerMetre(double pixelsPerMetre)
{
    m_legend->setPixelsPerMetre(pixelsPerMetre);
    m_trajectory->setPixelsPerMetre(pixelsPerMetre);
}

void PreviewOverlay::setMode(HeatMode mode)
{
    m_mode = mode;
    refreshHeat(true);
}

void PreviewOverlay::setResident(int resident)
{
    m_resident = resident;
    refreshHeat(true);
}

void PreviewOverlay::setSimulationShown(const QString &what)
{
    m_simulation = what;
    m_trajectory->setVisible(m_shown && m_simulation.isEmpty());
    m_legend->setPathShown(m_simulation.isEmpty() && m_controller->current() && m_controller->current()->plan);
    m_legend->setNote(note());
}

void PreviewOverlay::setShown(bool shown)
{
    m_shown = shown;
    m_trajectory->setVisible(shown && m_simulation.isEmpty());
    m_legend->setHeatShown(shown);
    refreshHeat(true);
}

void PreviewOverlay::onSnapshot()
{
    const SnapshotPtr s = m_controller->current();
    m_trajectory->setSnapshot(s);
    m_trajectory->setTime(m_controller->time());
    m_legend->setPathShown(s && s->plan && m_simulation.isEmpty());
    m_legend->setNote(note());
    refreshHeat(true);
}

void PreviewOverlay::setFollow(bool follow)
{
    m_follow = follow;
    m_followedTime = -1;
    if (follow)
        onTime();
}

void PreviewOverlay::onTime()
{
    const SnapshotPtr s = m_controller->current();
    // Only a move of the time follows the robot: a replan after an edit leaves the level alone.
    if (m_follow && s && s->plan && m_scene && s->pre->home().levelCount() > 1
        && m_controller->time() != m_followedTime) {
        m_followedTime = m_controller->time();
        m_scene->setCurrentLevel(s->plan->levelAt(m_followedTime));
    }
    m_trajectory->setTime(m_controller->time());
    m_legend->setTime(m_controller->time());
    refreshHeat(false);
}

void PreviewOverlay::refreshHeat(bool force)
{
    const SnapshotPtr s = m_controller->current();
    if (!m_shown || !s || !s->pre) {
        m_heat = {};
        m_heatStep = -1;
        m_scene->setRegionOverlay({});
        return;
    }
    // Reward and likelihoods change per planner step (Δt); evaluate once per step.
    const Seconds t = m_controller->time();
    const Seconds dt = s->pre->home().params.dt;
    const long long step = planStepIndex(t, s->query.start, dt);
    if (!force && step == m_heatStep)
        return;
    m_heatStep = step;
    m_heat = Heatmap::evaluate(*s, m_mode, m_resident, s->query.start + std::max(0LL, step) * dt);
    m_scene->setRegionOverlay(Heatmap::fills(*s, m_heat));
    m_legend->setHeat(m_heat);
    m_legend->setTime(t);
}

QString PreviewOverlay::note() const
{
    const SnapshotPtr s = m_controller->current();
    QStringList lines;
    if (!m_simulation.isEmpty())
        lines << tr("Simulation shown (%1): the planned path is hidden until you close the Simulation panel.")
                     .arg(m_simulation);
    if (m_controller->isPlanning())
        lines << tr("planning…");
    if (s && !s->plan)
        for (const Issue &issue : s->issues)
            if (issue.isError() || s->issues.size() == 1) {
                lines << (s->pre ? doc::issueLine(issue, s->pre->home()) : QString::fromStdString(issue.message));
                break;
            }
    return lines.join(QLatin1Char('\n'));
}

} // namespace musb::ui
