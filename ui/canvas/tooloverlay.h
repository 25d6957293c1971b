#pragma once
// What the current tool shows over the floor: previews, handles, highlights, snap marker, labels.

#include <QColor>
#include <QGraphicsItem>
#include <QPolygonF>
#include <QString>

#include <vector>

namespace musb::ui {

/// One item drawn above everything, in map coordinates but styled in screen pixels, so that a
/// handle stays 7 px wide at every zoom. Tools fill it; the floor never depends on it.
class ToolOverlay final : public QGraphicsItem
{
public:
    enum class HandleStyle { Normal, Hover, Selected };
    struct Line { QPolygonF points; QColor color; bool closed = false; bool dashed = false; double width = 2; };
    struct Handle { QPointF point; HandleStyle style = HandleStyle::Normal; };
    struct Label { QPointF point; QString text; };

    ToolOverlay();

    void clear();
    void addLine(const QPolygonF &points, const QColor &color, bool closed = false,
                 bool dashed = false, double width = 2);
    void addHandle(QPointF point, HandleStyle style = HandleStyle::Normal);
    void addLabel(QPointF point, const QString &text);
    void setSnapMarker(QPointF point, bool visible);
    /// Call after changing the content.
    void commit();
    /// The size of one screen pixel in metres, for the bounding rectangle's margin.
    void setPixelSize(double metres);

    const std::vector<Line> &lines() const { return m_lines; }
    const std::vector<Handle> &handles() const { return m_handles; }
    const std::vector<Label> &labels() const { return m_labels; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    std::vector<Line> m_lines;
    std::vector<Handle> m_handles;
    std::vector<Label> m_labels;
    QPointF m_snap;
    bool m_snapVisible = false;
    QRectF m_bounds;
    double m_pixel = 0.01;
};

} // namespace musb::ui
