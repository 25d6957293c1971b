#pragma once
// The planned path on the floor canvas, over the heatmap: passed part dimmed, direction marks,
// numbered search badges and the robot at the scrubbed time.

#include "previewsnapshot.h"

#include "document/plansequence.h"

#include <QFont>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QPolygonF>
#include <QStringList>

#include <utility>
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
    /// The level drawn (SPEC §14): the path's parts on it, its rooms' badges, and the robot
    /// while it is there.
    void setLevel(int level);
    int level() const { return m_level; }
    /// Whether the robot at the scrubbed time is on the level drawn.
    bool robotShown() const;
    /// The view's zoom: the path, badges and robot are sized in pixels, so the bounding
    /// rectangle's margin in metres grows as the view zooms out (0: not known, a 5 m margin).
    void setPixelsPerMetre(qreal pixelsPerMetre);
    Seconds time() const { return m_time; }
    bool hasPlan() const { return m_snapshot && m_snapshot->plan; }
    /// Where the robot marker is drawn (Plan::positionAt of the time, metres).
    QPointF robotPosition() const;

    /// The search badges' rectangles in device pixels under a painter's transform and font, as
    /// they are painted: each at its room's rep, moved below (else above) the room's name where
    /// it would hide it and the room has space; those the robot marker would cover sit just above
    /// the marker instead, stacked kBadgeGap apart.
    std::vector<QRectF> badgeRects(const QTransform &toDevice, const QFont &font) const;
    /// The path drawn on the level, in world metres: the passed pieces and those ahead.
    std::pair<std::vector<QPolygonF>, std::vector<QPolygonF>> pathPieces() const;
    /// The robot marker's outer radius in device pixels (its ring and the white around it).
    static constexpr qreal kRobotRing = 16;
    static constexpr qreal kBadgeGap = 2;

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    struct Badge
    {
        QPointF at;
        QRectF room;   ///< the room's bounding rectangle (metres), where its name is centred
        QString label;    ///< the room's name as the canvas shows it
        QString subtitle; ///< and the line under it (FloorScene::roomSubtitle)
        QStringList numbers; ///< the searches' numbers, in order
        Seconds firstStart = 0;
        Seconds lastEnd = 0;
        bool cut = false;
        QString text; ///< what the badge shows, made from numbers once
        int level = 0;
    };
    /// A badge's size in device pixels for its text.
    static QSizeF badgeSize(const QFontMetricsF &fm, const QString &text);
    void updateBounds();
    void paintPath(QPainter *p, const QTransform &toDevice) const;
    void paintBadges(QPainter *p, const QTransform &toDevice) const;
    void paintRobot(QPainter *p, const QTransform &toDevice) const;

    SnapshotPtr m_snapshot;
    Seconds m_time = 0;
    std::vector<Waypoint> m_track;
    std::vector<Badge> m_badges;
    QPointF m_start;
    int m_startLevel = 0;
    int m_level = 0;
    QRectF m_content; ///< the track, the start and the badges' rooms, in metres
    QRectF m_bounds;  ///< m_content with the pixels' margin at m_pixelsPerMetre
    qreal m_pixelsPerMetre = 0;
};

} // namespace musb::ui
