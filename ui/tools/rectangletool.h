#pragma once
// Draw a rectangular room.

#include "abstracttool.h"

namespace musb::ui {

/// Drag from one corner to the opposite one (or click both); Esc cancels.
class RectangleTool final : public AbstractTool
{
    Q_OBJECT
public:
    RectangleTool(EditorContext context, QObject *parent = nullptr);

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void abort() override;

private:
    enum class State { Idle, Dragging, WaitingForSecondCorner };
    void finish(QPointF corner);
    void redraw();

    State m_state = State::Idle;
    QPointF m_first;
    QPointF m_cursor;
};

} // namespace musb::ui
