#pragma once
// Edit the vertices of rooms, QGIS's vertex tool style.

#include "abstracttool.h"
#include "model/home.h"

#include "model/home.h"

#include "editing/changeevent.h"
#include "editing/floorverbs.h"

#include <optional>
#include <set>

namespace musb::ui {

/// Click or rubber-band vertices (Shift adds), drag them (shared vertices of adjacent rooms move
/// with them unless Ctrl+Shift is held when the drag starts), double-click a segment to insert a
/// vertex, Delete removes the selected ones, Esc cancels a drag or clears the selection.
class VertexTool final : public AbstractTool
{
    Q_OBJECT
public:
    using VertexRef = doc::VertexRef; ///< (region index, vertex index)

    VertexTool(EditorContext context, QObject *parent = nullptr);

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void mouseDoubleClicked(const ToolEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void abort() override;

    const std::set<VertexRef> &selection() const { return m_selected; }
    /// Whether these modifiers detach a vertex from its neighbours' (not Alt: desktops take it).
    static bool detaches(Qt::KeyboardModifiers modifiers);

private:
    enum class State { Idle, Pressed, Dragging, RubberBand };
    std::optional<VertexRef> vertexNear(QPointF p, double tolerance) const;
    void pushDrag(QPointF delta);
    void insertVertexAt(QPointF p, double tolerance);
    void deleteSelected(bool detach);
    void redraw();
    void onDocumentChanged(const doc::ChangeEvent &event);

    State m_state = State::Idle;
    std::set<VertexRef> m_selected;
    std::optional<VertexRef> m_hover;
    int m_hoverRegion = -1;
    QPointF m_press;
    QPointF m_grab;             ///< original position of the vertex under the cursor
    QPointF m_bandEnd;
    int m_mergeKey = -1;
    doc::FloorVerbs m_verbs;
    doc::VertexMove m_move;
};

} // namespace musb::ui
