#pragma once
// Draw a room as a polygon.

#include "abstracttool.h"

#include <QPolygonF>

namespace musb::ui {

/// Click the corners; click the first one again, press Enter or right-click to close;
/// Backspace removes the last corner; Esc drops the polygon.
class PolygonTool final : public AbstractTool
{
    Q_OBJECT
public:
    PolygonTool(EditorContext context, QObject *parent = nullptr);

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void mouseDoubleClicked(const ToolEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void abort() override;

    const QPolygonF &points() const { return m_points; }

private:
    void finish();
    void redraw();

    QPolygonF m_points;
    QPointF m_cursor;
    bool m_overFirst = false;
};

} // namespace musb::ui
