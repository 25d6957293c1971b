#include "experimentchartwidget.h"

#include "rendering/dayschart.h"
#include "rendering/experimentchart.h"

#include <QPainter>

namespace musb::ui {

ExperimentChartWidget::ExperimentChartWidget(QWidget *parent)
    : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ExperimentChartWidget::setResult(std::shared_ptr<const ExperimentResult> result)
{
    m_result = std::move(result);
    m_days.reset();
    update();
}

void ExperimentChartWidget::setDays(std::shared_ptr<const DaysExperimentResult> days)
{
    m_days = std::move(days);
    m_result.reset();
    update();
}

void ExperimentChartWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    if (m_days && !m_days->days.empty()) {
        doc::DaysChart(*m_days).paint(p, QRectF(rect()));
        return;
    }
    if (!m_result || m_result->cells.empty()) {
        p.setPen(QColor(0x55, 0x55, 0x55));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("The success rates over the deadline (the paper's Fig. 5) appear here after a run."));
        return;
    }
    doc::ExperimentChart(*m_result).paint(p, QRectF(rect()));
}

} // namespace musb::ui
