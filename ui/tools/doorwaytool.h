#pragma once
// Place doorways on shared walls and drag their ends along the wall.

#include "abstracttool.h"

#include "canvas/floorgeometry.h"

#include <optional>

namespace musb::ui {

/// Hovering a shared wall highlights it; a click places a doorway of the configured width centred
/// there; Shift-click opens the whole shared edge; a doorway's end drags along its wall.
class DoorwayTool final : public AbstractTool
{
    Q_OBJECT
public:
    DoorwayTool(EditorContext context, QObject *parent = nullptr);

    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    void abort() override;

    /// The doorway a click at p would place (whole wall if wholeEdge), or nullopt off a shared wall.
    std::optional<musb::Doorway> doorwayAt(QPointF p, double tolerance, bool wholeEdge) const;

private:
    struct EndRef { int doorway = -1; int end = 0; };
    std::optional<EndRef> endNear(QPointF p, double tolerance) const;
    void dragEnd(QPointF p);
    void redraw(QPointF cursor, double tolerance, bool wholeEdge);

    bool m_dragging = false;
    EndRef m_end;
    SharedWall m_wall;
    musb::Doorway m_startDoor;
    int m_mergeKey = -1;
};

} // namespace musb::ui
