#pragma once
// The floor canvas: map coordinates with y up, wheel zoom, middle-button and Space-drag pan,
// a scale bar, a grid, and the current tool receiving the mouse and keys.

#include <QGraphicsView>
#include <QPointer>

namespace musb::ui {

class AbstractTool;
class Snapper;

/// The QGraphicsView of the floor; it owns no model state, it forwards input to the current tool.
class FloorView final : public QGraphicsView
{
    Q_OBJECT
public:
    explicit FloorView(QWidget *parent = nullptr);

    void setTool(AbstractTool *tool);
    AbstractTool *tool() const { return m_tool; }
    void setSnapper(Snapper *snapper);

    double pixelsPerMetre() const { return transform().m11(); }
    /// Zoom so that 1 m is this many pixels, keeping the view centre.
    void setPixelsPerMetre(double ppm);
    void zoomBy(double factor, QPoint anchor);
    /// Shows the rect whole; until the user zooms or pans, the view fits it again whenever it
    /// is resized (a home opened before the window is shown is fitted to the shown canvas).
    void fitRect(const QRectF &rect);
    bool isFitted() const { return !m_fitted.isEmpty(); }
    QPointF viewCentre() const;
    /// Off when the window shows the scale beside the canvas instead of over the floor.
    void setScaleBarShown(bool shown);

signals:
    void cursorMoved(QPointF mapPosition);
    void zoomChanged(double pixelsPerMetre);
    /// A right-click the tool does not use: the window shows the menu of what is there.
    void contextMenuRequested(QPointF mapPosition, QPoint globalPosition);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;

private:
    void startPan(QPoint at);
    void applyFit();
    void drawScaleBar(QPainter *painter);

    QPointer<AbstractTool> m_tool;
    Snapper *m_snapper = nullptr;
    bool m_panning = false;
    bool m_spaceHeld = false;
    bool m_scaleBar = true;
    QPoint m_panLast;
    QRectF m_fitted; ///< kept fitted while not empty
};

} // namespace musb::ui
