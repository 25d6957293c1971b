#pragma once
// The simulation's playback on the floor canvas: the residents as labelled dots (whom to find in
// colour: still wanted, met while unavailable, found), the robot with its sensing range and its
// trail so far, and where it found whom.

#include "simulationrun.h"

#include <QGraphicsObject>
#include <QPolygonF>

#include <memory>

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
    QRectF m_bounds;
};

} // namespace musb::ui
