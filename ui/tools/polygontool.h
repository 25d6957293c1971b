#pragma once
// Draw a room as a polygon.

#include "abstracttool.h"

#include <QPolygonF>
#include <QString>

#include <optional>

namespace musb::ui {

/// Click the corners; click the first one again, press Enter or right-click to close;
/// Backspace removes the last corner; Esc drops the polygon. The next corner can also be typed
/// (see parseCorner) and is placed with Enter.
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
    bool usesRightButton() const override { return true; } ///< right-click ends or cancels

    const QPolygonF &points() const { return m_points; }
    /// What has been typed for the next corner.
    const QString &typed() const { return m_typed; }

    /// A typed corner: "x, y" in metres; "@dx, dy" from the last corner; "length<angle" or
    /// "@length<angle" from the last corner, the angle in degrees counter-clockwise from the x
    /// axis. Decimals take a point; with ";" between the two numbers, a decimal comma works too.
    /// nullopt for text that does not parse, or a relative corner without a last one.
    static std::optional<QPointF> parseCorner(const QString &text, std::optional<QPointF> last);

private:
    void finish();
    bool typeKey(QKeyEvent *event);
    void placeTyped();
    void redraw();

    QPolygonF m_points;
    QPointF m_cursor;
    bool m_overFirst = false;
    QString m_typed;
};

} // namespace musb::ui
