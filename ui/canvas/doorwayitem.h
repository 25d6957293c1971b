#pragma once
// A doorway as the canvas draws it.

#include <QGraphicsItem>
#include <QLineF>
#include <QString>

namespace musb {
struct Doorway;
}

namespace musb::ui {

/// The view of one musb::Doorway: a thick green gap in the wall, red with bars when closed.
class DoorwayItem final : public QGraphicsItem
{
public:
    enum class Problem { None, Warning, Error };
    enum { Type = UserType + 2 };

    DoorwayItem();
    int type() const override { return Type; }

    void sync(const musb::Doorway &doorway);
    void setSelectedState(bool selected);
    void setProblem(Problem problem);
    QLineF line() const { return m_line; }
    QString doorwayId() const { return m_id; }
    Problem problem() const { return m_problem; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    QLineF m_line;
    QString m_id;
    bool m_closed = false;
    bool m_selected = false;
    Problem m_problem = Problem::None;
};

} // namespace musb::ui
