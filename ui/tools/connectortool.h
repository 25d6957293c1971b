#pragma once
// Place a lift (its door on each level in turn) or stairs (two ends on two levels).

#include "abstracttool.h"

#include "model/home.h"

#include <vector>

namespace musb::ui {

/// Click inside a room at the connector's door: that level's stop. A lift takes one stop per
/// level (switch levels with Page Up / Page Down and click again; Enter or a double click ends
/// it, Esc cancels); stairs end at their second stop, on another level. The connector is one
/// undo step (doc::LevelVerbs::addConnector).
class ConnectorTool final : public AbstractTool
{
    Q_OBJECT
public:
    ConnectorTool(EditorContext context, musb::Connector::Kind kind, QObject *parent = nullptr);

    musb::Connector::Kind kind() const { return m_kind; }
    const std::vector<musb::ConnectorStop> &stops() const { return m_stops; }

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void mouseDoubleClicked(const ToolEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void abort() override;
    bool usesRightButton() const override { return true; } ///< right-click ends or cancels
    /// Adds the connector of the stops placed so far (a lift: two or more); false if too few.
    bool finish();

private:
    enum class State { Idle, Placing };
    void addStop(QPointF at);
    void redraw();
    QString prompt() const;

    musb::Connector::Kind m_kind;
    State m_state = State::Idle;
    std::vector<musb::ConnectorStop> m_stops;
};

} // namespace musb::ui
