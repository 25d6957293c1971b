#pragma once
// One stop of a lift or a staircase on the floor canvas, with the levels it leads to.

#include <QGraphicsItem>
#include <QString>

namespace musb {
struct Connector;
struct Home;
}

namespace musb::ui {

/// The view of one musb::ConnectorStop (SPEC §14): a lift's door or a staircase's end, drawn in
/// screen pixels at its door, labelled "Lift A → First floor, Second floor".
class ConnectorItem final : public QGraphicsItem
{
public:
    enum { Type = UserType + 3 };

    ConnectorItem();
    int type() const override { return Type; }

    /// Copies what it draws: stop `stop` of connector c of home.
    void sync(const musb::Home &home, const musb::Connector &c, int stop);
    QString connectorId() const { return m_id; }
    int stop() const { return m_stop; }
    int level() const { return m_level; }
    /// What the label says (the connector's name and where it leads).
    QString label() const { return m_label; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    QString m_id;
    QString m_label;
    int m_stop = 0;
    int m_level = 0;
    bool m_lift = true;
    bool m_barred = false; ///< a lift the robot may not ride
    QRectF m_bounds;
};

} // namespace musb::ui
