#include "timeplotwidget.h"

#include <QMouseEvent>
#include <QPainter>

namespace musb::ui {

TimePlotWidget::TimePlotWidget(QWidget *parent)
    : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(false);
    m_plot.setFontPixelSize(qMax(12, fontInfo().pixelSize()));
}

void TimePlotWidget::setPlot(doc::TimePlot plot)
{
    plot.setCursor(m_plot.cursor());
    plot.setFontPixelSize(qMax(12, fontInfo().pixelSize()));
    m_plot = std::move(plot);
    update();
}

void TimePlotWidget::setCursor(Seconds t)
{
    m_plot.setCursor(t);
    update();
}

void TimePlotWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    m_plot.paint(p, QRectF(rect()));
}

void TimePlotWidget::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && !m_plot.series().empty())
        emit timeRequested(m_plot.timeAt(QRectF(rect()), event->position().x()));
}

void TimePlotWidget::mouseMoveEvent(QMouseEvent *event)
{
    if ((event->buttons() & Qt::LeftButton) && !m_plot.series().empty())
        emit timeRequested(m_plot.timeAt(QRectF(rect()), event->position().x()));
}

} // namespace musb::ui
