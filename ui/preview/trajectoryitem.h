#pragma once
// The planned path on the floor canvas, over the heatmap: passed part dimmed, direction marks,
// numbered search badges and the robot at the scrubbed time.

#include "previewsnapshot.h"

#include "document/plansequence.h"

#include <QFont>
#include <QGraphicsItem>
#include <QPolygonF>
#include <QStringList>

#include <vector>

namespace musb::ui {

/// The view of one Plan's track (Plan::track through the door midpoints) at one time.
class TrajectoryItem final : public QGraphicsItem
{
public:
    enum { Type = UserType + 40 };

    TrajectoryItem();
    int type() const override { return Type; }

    /// The plan to draw (none: the item draws nothing).
    void setSnapshot(const SnapshotPtr &snapshot);
    void setTime(Seconds t);
    Seconds time() const { return m_time; }
    bool hasPlan() const { return m_snapshot && m_snapshot->plan; }
    /// Where the robot marker is drawn (Plan::positionAt of the time, metres).
    QPointF robotPosition() const;

    /// The search badges' rectangles in device pixels under a painter's transform and font, as
    /// they are painted: those the robot marker would cover sit just above the marker instead,
    /// stacked kBadgeGap apart.
    std::vector<QRectF> badgeRects(const QTransform &toDevice, const QFont &font) const;
    /// The robot marker's outer radius in device pixels (its ring and the white around it).
    static constexpr qreal kRobotRing = 16;
    static constexpr qreal kBadgeGap = 2;

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    struct Badge
    {
        QPointF at;
        QStringList numbers; ///< the searches' numbers, in order
        Seconds firstStart = 0;
        Seconds lastEnd = 0;
        bool cut = false;
        QString text; ///< what the badge shows, made from numbers once
    };
    void paintPath(QPainter *p, const QTransform &toDevice) const;
    void paintBadges(QPainter *p, const QTransform &toDevice) const;
    void paintRobot(QPainter *p, const QTransform &toDevice) const;

    SnapshotPtr m_snapshot;
    Seconds m_time = 0;
    std::vector<Waypoint> m_track;
    std::vector<Badge> m_badges;
    QPointF m_start;
    QRectF m_bounds;
};

} // namespace musb::ui
