#include "floorview.h"
#include "localeformat.h"

#include "snapper.h"
#include "tools/abstracttool.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace musb::ui {

namespace {
constexpr double kMinPpm = 0.5;
constexpr double kMaxPpm = 2000;
}

FloorView::FloorView(QWidget *parent)
    : QGraphicsView(parent)
{
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    // The grid is drawn once per zoom and scroll, not for every repaint of the plan over it.
    setCacheMode(QGraphicsView::CacheBackground);
    setDragMode(QGraphicsView::NoDrag);
    setFocusPolicy(Qt::StrongFocus);
    setTransform(QTransform::fromScale(20, -20)); // world y up
    // Scrolling by hand keeps what the user scrolled to, as zooming and panning do.
    for (QScrollBar *bar : {horizontalScrollBar(), verticalScrollBar()})
        connect(bar, &QScrollBar::actionTriggered, this, [this] { m_fitted = {}; });
}

void FloorView::setTool(AbstractTool *tool)
{
    if (m_tool)
        m_tool->deactivate();
    m_tool = tool;
    if (m_tool)
        m_tool->activate();
    viewport()->setCursor(m_tool ? m_tool->cursor() : Qt::ArrowCursor);
}

void FloorView::setSnapper(Snapper *snapper)
{
    m_snapper = snapper;
    connect(snapper, &Snapper::changed, this, [this] {
        resetCachedContent(); // the grid's size or its being shown changed
        viewport()->update();
    });
}

void FloorView::setPixelsPerMetre(double ppm)
{
    m_fitted = {};
    ppm = std::clamp(ppm, kMinPpm, kMaxPpm);
    const QPointF centre = viewCentre();
    setTransform(QTransform::fromScale(ppm, -ppm));
    centerOn(centre);
    emit zoomChanged(ppm);
}

void FloorView::zoomBy(double factor, QPoint anchor)
{
    m_fitted = {};
    const QPointF before = mapToScene(anchor);
    const double ppm = std::clamp(pixelsPerMetre() * factor, kMinPpm, kMaxPpm);
    setTransform(QTransform::fromScale(ppm, -ppm));
    // Keep the point under the cursor where it was.
    const QPointF after = mapToScene(anchor);
    const QPointF shift = (after - before) * ppm;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - static_cast<int>(std::lround(shift.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + static_cast<int>(std::lround(shift.y())));
    emit zoomChanged(ppm);
}

void FloorView::fitRect(const QRectF &rect)
{
    if (rect.isEmpty())
        return;
    m_fitted = rect;
    applyFit();
}

void FloorView::applyFit()
{
    const QRectF &rect = m_fitted;
    const QSizeF area = viewport()->size() - QSize(40, 40);
    const double ppm = std::clamp(std::min(area.width() / rect.width(), area.height() / rect.height()),
                                  kMinPpm, kMaxPpm);
    setTransform(QTransform::fromScale(ppm, -ppm));
    centerOn(rect.center());
    emit zoomChanged(ppm);
}

void FloorView::setScaleBarShown(bool shown)
{
    m_scaleBar = shown;
    viewport()->update();
}

QPointF FloorView::viewCentre() const
{
    return mapToScene(viewport()->rect().center());
}

void FloorView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    zoomBy(std::pow(1.2, steps), event->position().toPoint());
    event->accept();
}

void FloorView::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    if (isFitted())
        applyFit();
}

void FloorView::startPan(QPoint at)
{
    m_fitted = {};
    m_panning = true;
    m_panLast = at;
    viewport()->setCursor(Qt::ClosedHandCursor);
}

void FloorView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
        startPan(event->position().toPoint());
        return;
    }
    if (m_tool)
        m_tool->mousePressed(ToolEvent::from(*this, *event));
}

void FloorView::contextMenuEvent(QContextMenuEvent *event)
{
    event->accept();
    if (m_tool && m_tool->usesRightButton())
        return;
    emit contextMenuRequested(mapToScene(event->pos()), event->globalPos());
}

void FloorView::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint at = event->position().toPoint();
    if (m_panning) {
        const QPoint d = at - m_panLast;
        m_panLast = at;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        return;
    }
    emit cursorMoved(mapToScene(at));
    if (m_tool)
        m_tool->mouseMoved(ToolEvent::from(*this, *event));
}

void FloorView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning) {
        m_panning = false;
        viewport()->setCursor(m_spaceHeld ? Qt::OpenHandCursor : (m_tool ? m_tool->cursor() : Qt::ArrowCursor));
        return;
    }
    if (m_tool)
        m_tool->mouseReleased(ToolEvent::from(*this, *event));
}

void FloorView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (m_tool)
        m_tool->mouseDoubleClicked(ToolEvent::from(*this, *event));
}

void FloorView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        return;
    }
    if (m_tool && m_tool->keyPressed(event))
        return;
    QGraphicsView::keyPressEvent(event);
}

void FloorView::keyReleaseEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        if (!m_panning)
            viewport()->setCursor(m_tool ? m_tool->cursor() : Qt::ArrowCursor);
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

void FloorView::leaveEvent(QEvent *event)
{
    if (m_tool)
        m_tool->cursorLeft();
    QGraphicsView::leaveEvent(event);
}

void FloorView::drawBackground(QPainter *painter, const QRectF &rect)
{
    QGraphicsView::drawBackground(painter, rect);
    if (!m_snapper || !m_snapper->isEnabled() || !m_snapper->gridEnabled())
        return;
    // Grid lines only while they are at least 8 px apart; otherwise every 10th.
    double step = m_snapper->gridSize();
    while (step * pixelsPerMetre() < 8)
        step *= 10;
    QPen pen(QColor(0, 0, 0, 28), 1);
    pen.setCosmetic(true);
    painter->setPen(pen);
    QVector<QLineF> lines;
    for (double x = std::floor(rect.left() / step) * step; x <= rect.right(); x += step)
        lines << QLineF(x, rect.top(), x, rect.bottom());
    for (double y = std::floor(rect.top() / step) * step; y <= rect.bottom(); y += step)
        lines << QLineF(rect.left(), y, rect.right(), y);
    painter->drawLines(lines);
}

void FloorView::drawForeground(QPainter *painter, const QRectF &)
{
    painter->save();
    painter->resetTransform();
    if (m_scaleBar)
        drawScaleBar(painter);
    painter->restore();
}

void FloorView::drawScaleBar(QPainter *painter)
{
    // The longest of 1, 2, 5 × 10^k metres that fits in 150 px.
    const double ppm = pixelsPerMetre();
    double metres = std::pow(10.0, std::floor(std::log10(150 / ppm)));
    for (double m : {5.0, 2.0, 1.0})
        if (metres * m * ppm <= 150) {
            metres *= m;
            break;
        }
    const int length = static_cast<int>(std::lround(metres * ppm));
    const QPoint origin(16, viewport()->height() - 18);
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->fillRect(QRect(origin.x() - 6, origin.y() - 22, length + 12, 30), QColor(255, 255, 255, 200));
    painter->setPen(QPen(Qt::black, 2));
    painter->drawLine(origin, origin + QPoint(length, 0));
    painter->drawLine(origin, origin + QPoint(0, -6));
    painter->drawLine(origin + QPoint(length, 0), origin + QPoint(length, -6));
    const QString label = metres >= 1 ? tr("%1 m").arg(localeformat::number(metres)) : tr("%1 cm").arg(localeformat::number(metres * 100));
    painter->drawText(QRect(origin.x(), origin.y() - 22, length, 16), Qt::AlignCenter, label);
}

} // namespace musb::ui
