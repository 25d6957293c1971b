#pragma once
// Measure a distance on the floor.

#include "abstracttool.h"

namespace musb::ui {

/// Press and drag (or click twice) to measure; the distance shows on the canvas and in the
/// status bar; Esc clears.
class MeasureTool final : public AbstractTool
{
    Q_OBJECT
public:
    MeasureTool(EditorContext context, QObject *parent = nullptr);

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void abort() override;

    double length() const;

private:
    enum class State { Idle, Measuring, Shown };
    void redraw();

    State m_state = State::Idle;
    QPointF m_from, m_to;
    bool m_dragged = false;
};

} // namespace musb::ui
