#pragma once
// The simulation's playback on the floor canvas: the residents as labelled dots (whom to find in
// colour: still wanted, met while unavailable, found), the robot with its sensing range and its
// trail so far, and where it found whom.

#include "simulationrun.h"

#include <QGraphicsObject>
#include <QPolygonF>

#include <memory>
#include <vector>

namespace musb::ui {

/// A view of one SimulationRun at one time, in the scene's metres (labels in screen pixels).
class SimulationOverlayItem final : public QGraphicsObject
{
    Q_OBJECT
public:
    explicit SimulationOverlayItem(QGraphicsItem *parent = nullptr);

    void setRun(std::shared_ptr<const SimulationRun> run);
    const SimulationRun *run() const { return m_run.get(); }
    void setTime(Seconds t);
    /// The level drawn (SPEC §14): the robot, residents and trail on it; someone in a lift or on
    /// the stairs (no region) is on none.
    void setLevel(int level);
    int level() const { return m_level; }
    /// Whether the robot of the frame shown is on the level drawn.
    bool robotShown() const;
    Seconds time() const { return m_time; }
    /// The frame drawn (null without a run).
    const TraceFrame *frame() const;
    /// Where the robot marker is drawn (scene coordinates).
    QPointF robotPosition() const;

    /// What the overlay says about a queried resident at the current time.
    enum class Status { NotQueried, Wanted, MetUnavailable, Found };
    Status status(int resident) const;
    static QColor statusColour(Status status);

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void paintResidents(QPainter *p, const TraceFrame &f) const;
    void paintEvents(QPainter *p) const;
    void paintRobot(QPainter *p, const TraceFrame &f) const;
    void paintLabels(QPainter *p, const TraceFrame &f) const;

    std::shared_ptr<const SimulationRun> m_run;
    Seconds m_time = 0;
    QPolygonF m_trail; ///< the robot at every trace frame
    std::vector<int> m_trailLevel; ///< and its level there (-1: riding)
    int m_level = 0;
    bool onLevel(RegionIndex region) const;
    QRectF m_bounds;
};

} // namespace musb::ui
