#pragma once
// Select and move rooms and doorways.

#include "abstracttool.h"
#include "model/home.h"

#include "model/home.h"

#include "model/home.h"

#include <QRectF>

namespace musb::ui {

/// Click selects (Shift adds, Ctrl toggles), a drag on empty floor selects by rubber band, a drag
/// on a selected room moves the selection (one undo step), arrow keys nudge, Delete removes.
class SelectTool final : public AbstractTool
{
    Q_OBJECT
public:
    SelectTool(EditorContext context, QObject *parent = nullptr);
    QCursor cursor() const override { return Qt::ArrowCursor; }

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void abort() override;
    /// Switching tools keeps the selection (Esc clears it).
    void deactivate() override;

    /// Translates the selected rooms (and the doorways between them) as one command.
    void moveSelection(QPointF delta);
    void deleteSelection();

private:
    /// The selected rooms and the doorways between them, as they were when a move began.
    struct Snapshot {
        std::vector<std::pair<int, musb::Region>> regions;
        std::vector<std::pair<int, musb::Doorway>> doorways;
    };
    Snapshot snapshotSelection() const;
    void pushMove(const Snapshot &from, QPointF delta, int mergeKey);

    enum class State { Idle, Pressed, Moving, RubberBand };
    void updateRubberBand(QPointF at);
    void finishRubberBand(Qt::KeyboardModifiers modifiers);

    State m_state = State::Idle;
    QPointF m_press;
    QPointF m_anchor;       ///< the grabbed point the move is measured from
    Snapshot m_start;
    QRectF m_band;
    int m_mergeKey = -1;
    std::vector<QPointF> m_movingPoints;
};

} // namespace musb::ui
