#pragma once
// The robot's pose drawn live on the floor (SPEC §11): a disc of the robot's footprint with a
// heading wedge, in metres, and over it a marker of fixed screen size — a robot with its heading
// and the label "Robot" — so that it reads at any zoom; moved at most once per screen refresh
// however fast poses arrive.

#include <QGraphicsObject>
#include <QPointF>
#include <QTimer>

namespace musb::ui {

class RobotMarker;

/// A view of the robot's latest /amcl_pose; setPose() only records, the next frame shows it.
class RobotPoseItem final : public QGraphicsObject
{
    Q_OBJECT
public:
    /// radius: the robot's footprint in metres.
    explicit RobotPoseItem(double radius = 0.45, QGraphicsItem *parent = nullptr);

    /// Records a pose (x, y in metres in the map frame, yaw in radians counter-clockwise from +x).
    void setPose(double x, double y, double yaw);
    /// The pose shown now (the last one recorded, once its frame has been drawn).
    QPointF shownPosition() const { return pos(); }
    double shownYaw() const { return m_shownYaw; }
    /// How many times the item actually moved: at most one per frame.
    int moves() const { return m_moves; }
    /// A live link draws the robot solid; without one, its last known pose is drawn hollow.
    void setLive(bool live);
    /// Whether the robot is on the level the canvas shows (SPEC §14); drawn only there.
    void setOnShownLevel(bool on);
    bool isOnShownLevel() const { return m_onLevel; }
    bool isLive() const { return m_live; }
    /// The marker's label ("Robot", "Robot (last seen)"): what the user reads beside it.
    QString label() const;

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void applyPending();

    double m_radius;
    QPointF m_pendingPos;
    double m_pendingYaw = 0;
    double m_shownYaw = 0;
    bool m_live = false;
    bool m_onLevel = true;
    bool m_hasPose = false;
    int m_moves = 0;
    QTimer m_frame;
    RobotMarker *m_marker = nullptr;
};

} // namespace musb::ui
