#pragma once
// A region of the floor as the canvas draws it.

#include <QColor>
#include <QFontMetricsF>
#include <QGraphicsItem>
#include <QPolygonF>
#include <QString>

namespace musb {
struct Region;
}

namespace musb::ui {

/// The view of one musb::Region: filled with its class colour, hatched where the robot is barred,
/// outlined red or orange while validation finds a fault or a warning, labelled when it fits.
class RegionItem final : public QGraphicsItem
{
public:
    enum class Problem { None, Warning, Error };
    enum { Type = UserType + 1 };

    RegionItem();
    int type() const override { return Type; }

    /// Copies what it draws from the model (call again after the region changed).
    void sync(const musb::Region &region, const QColor &fill, const QString &subtitle);
    /// The region's polygon as the canvas draws it (metres, the closing vertex dropped).
    static QPolygonF outline(const musb::Region &region);
    /// The room's name as the canvas shows it: its name, else its id.
    static QString labelOf(const musb::Region &region);
    /// Where the name (and the subtitle under it, if that fits too) is drawn in a room whose
    /// bounding rectangle is `device` pixels: centred; null where the name does not fit.
    static QRectF labelRect(const QRectF &device, const QFontMetricsF &fm, const QString &label,
                            const QString &subtitle, bool *twoLines = nullptr);
    void setSelectedState(bool selected);
    /// Drawn as another level's room under the current one ("onion skin"): its outline only.
    void setGhost(bool ghost);
    bool isGhost() const { return m_ghost; }
    void setProblem(Problem problem);
    /// A preview overlay (the heatmap) fills the room instead of its class colour; an invalid
    /// colour restores the class colour. sync() keeps it.
    void setOverlayFill(const QColor &fill);
    /// The colour the room is filled with now.
    QColor fill() const { return m_overlay.isValid() ? m_overlay : m_fill; }

    const QPolygonF &polygon() const { return m_polygon; }
    QString regionId() const { return m_id; }
    Problem problem() const { return m_problem; }
    bool contains(const QPointF &point) const override;

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    QPolygonF m_polygon;
    QRectF m_bounds;
    QColor m_fill;
    QColor m_overlay;
    QString m_id;
    QString m_label;
    QString m_subtitle;
    bool m_barred = false;
    bool m_quiet = false;
    bool m_selected = false;
    bool m_ghost = false;
    Problem m_problem = Problem::None;
};

} // namespace musb::ui
