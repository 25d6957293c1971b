#pragma once
// What a tool works with: the document, the canvas, the snapper, the overlay, the tool settings.

#include <QString>

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

class FloorScene;
class FloorView;
class Snapper;
class ToolOverlay;

/// The settings tools share (the toolbar edits them).
struct ToolSettings final
{
    QString newRoomClass;     ///< class of the rooms the drawing tools create
    double doorWidth = 0.9;   ///< metres, for a click of the doorway tool
    double nudgeStep = 0.1;   ///< metres per arrow key (×10 with Shift) when the grid is off
};

/// The pointers every tool needs, owned by the floor editor (the main window).
struct EditorContext final
{
    doc::EditorDocument *document = nullptr;
    FloorScene *scene = nullptr;
    FloorView *view = nullptr;
    Snapper *snapper = nullptr;
    ToolOverlay *overlay = nullptr;
    ToolSettings *settings = nullptr;
};

} // namespace musb::ui
