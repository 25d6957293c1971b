#pragma once
// The base of the floor editor's tools: a state machine over mouse and key input with an abort path.

#include "editorcontext.h"

#include <QCursor>
#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QPointF>

class QKeyEvent;
class QMouseEvent;

namespace musb::ui {

class FloorView;

/// One mouse or key event of the canvas in map coordinates.
struct ToolEvent final
{
    QPointF map;                 ///< the cursor in map coordinates (metres, y up)
    QPoint view;                 ///< the cursor in viewport pixels
    Qt::MouseButton button = Qt::NoButton;
    Qt::KeyboardModifiers modifiers;
    double pixelsPerMetre = 1;

    static ToolEvent from(const FloorView &view, const QMouseEvent &event);
    double pixels(double n) const { return n / pixelsPerMetre; } ///< n screen pixels in metres
};

/// A tool (Tiled's AbstractTool): it reads the model, draws on the overlay, and changes the
/// model only by pushing commands. Esc calls abort(), which cancels whatever is in progress.
class AbstractTool : public QObject
{
    Q_OBJECT
public:
    AbstractTool(EditorContext context, const QString &name, const QIcon &icon,
                 const QKeySequence &shortcut, QObject *parent = nullptr);

    QString name() const { return m_name; }
    QIcon icon() const { return m_icon; }
    QKeySequence shortcut() const { return m_shortcut; }
    virtual QCursor cursor() const { return Qt::CrossCursor; }

    virtual void activate();
    virtual void deactivate();
    virtual void mousePressed(const ToolEvent &event) = 0;
    virtual void mouseMoved(const ToolEvent &event) = 0;
    virtual void mouseReleased(const ToolEvent &event) = 0;
    virtual void mouseDoubleClicked(const ToolEvent &event);
    /// Returns whether the key was used. Esc is routed to abort().
    virtual bool keyPressed(QKeyEvent *event);
    virtual void cursorLeft();
    /// Cancels the action in progress (a drag, a polygon being drawn), leaving the model as before.
    virtual void abort() = 0;
    /// Whether the tool uses the right button itself (then the canvas shows no context menu).
    virtual bool usesRightButton() const { return false; }

signals:
    void statusMessage(const QString &message);

protected:
    /// The cursor snapped as the snapper says (Ctrl inverts), with the marker on the overlay.
    QPointF snapped(const ToolEvent &event, const std::vector<QPointF> &ignore = {});
    void showSnapMarker(bool visible);
    /// Pushes AddRegion for a new room of the configured class (false if it has no area).
    bool addRoom(const QPolygonF &vertices);

    EditorContext m_ctx;
    QPointF m_lastSnap;
    bool m_lastSnapVisible = false;

private:
    QString m_name;
    QIcon m_icon;
    QKeySequence m_shortcut;
};

} // namespace musb::ui
