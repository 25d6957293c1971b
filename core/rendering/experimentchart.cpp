#include "rendering/experimentchart.h"

#include <QCoreApplication>

#include "planning/plannerregistry.h"
#include "simulation/daysexperiment.h"
#include "rendering/painting.h"
#include "rendering/pngimage.h"
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <functional>

namespace musb::doc {

namespace {

constexpr qreal kPanelWidth = 560;
constexpr qreal kHeight = 620;
constexpr qreal kMargin = 24;
constexpr qreal kTitleHeight = 48;
constexpr qreal kLegendHeight = 44;
const QColor kText(0x22, 0x22, 0x22);
const QColor kGrid(0xdd, 0xdd, 0xdd);

} // namespace

ExperimentChart::ExperimentChart(const ExperimentResult &result)
    : m_result(result)
{}

QColor ExperimentChart::strategyColour(const std::string &strategy)
{
    // A learner's learning run ("musb-belief+learned") in its learner's colour, as the days chart draws it.
    if (const PlannerInfo *p = planners::find(strategyOfRow(strategy))) {
        switch (p->id) {
        case PlannerId::Musb:
            return QColor(0x1f, 0x5f, 0xbf);
        case PlannerId::MusbMemory:
            return QColor(0x7b, 0x3f, 0xb5);
        case PlannerId::WeightedWalk:
            return QColor(0xe6, 0x7e, 0x22);
        case PlannerId::RandomWalk:
            return QColor(0x5d, 0x8a, 0x3a);
        case PlannerId::MusbBelief: // apart from the walks' orange and green and musb-memory's purple
            return QColor(0xc0, 0x1f, 0x4f);
        case PlannerId::Oracle: // the limit, not a strategy to pick: near black
            return QColor(0x33, 0x33, 0x33);
        }
    }
    return QColor::fromHsv(int(std::hash<std::string>{}(strategy) % 360), 160, 170);
}

QSizeF ExperimentChart::sceneSize() const
{
    const qreal panels = std::max<size_t>(1, m_result.options.ns.size());
    return {2 * kMargin + panels * kPanelWidth, kHeight};
}

void ExperimentChart::paint(QPainter &p, const QRectF &target) const
{
    const QSizeF scene = sceneSize();
    const qreal s = std::min(target.width() / scene.width(), target.height() / scene.height());
    p.save();
    p.translate(target.left() + (target.width() - scene.width() * s) / 2,
                target.top() + (target.height() - scene.height() * s) / 2);
    p.scale(s, s);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(QRectF(QPointF(0, 0), scene), Qt::white);
    p.setPen(kText);
    const QString title = m_title.isEmpty()
        ? QCoreApplication::translate("musb::doc", "Success rate over the deadline (the paper's Fig. 5), %1 runs per point, ± 1 standard error")
              .arg(m_result.options.runs)
        : m_title;
    // A chart of one or two panels is narrower than its title: smaller type on two lines, not cut.
    const QRectF titleBox(kMargin, 0, scene.width() - 2 * kMargin, kTitleHeight);
    QFont titleFont = pixelFont(22, true);
    while (titleFont.pixelSize() > 11
           && QFontMetricsF(titleFont).boundingRect(titleBox, Qt::TextWordWrap, title).height() > titleBox.height())
        titleFont.setPixelSize(titleFont.pixelSize() - 1);
    p.setFont(titleFont);
    p.drawText(titleBox, Qt::AlignVCenter | Qt::AlignLeft | Qt::TextWordWrap, title);
    for (size_t i = 0; i < m_result.options.ns.size(); ++i)
        paintPanel(p, QRectF(kMargin + i * kPanelWidth, kTitleHeight, kPanelWidth, kHeight - kTitleHeight - kLegendHeight),
                   m_result.options.ns[i]);
    paintLegend(p, QRectF(kMargin, kHeight - kLegendHeight, scene.width() - 2 * kMargin, kLegendHeight));
    p.restore();
}

void ExperimentChart::paintPanel(QPainter &p, const QRectF &frame, int n) const
{
    const std::vector<int> &deadlines = m_result.options.deadlinesMin;
    const qreal maxX = *std::max_element(deadlines.begin(), deadlines.end());
    const QRectF plot(frame.left() + 90, frame.top() + 40, frame.width() - 116, frame.height() - 100);
    auto at = [&](double minutes, double rate) {
        return QPointF(plot.left() + plot.width() * minutes / maxX, plot.bottom() - plot.height() * rate);
    };

    p.setFont(pixelFont(20, true));
    p.setPen(kText);
    p.drawText(QRectF(plot.left(), frame.top(), plot.width(), 36), Qt::AlignCenter, QStringLiteral("N = %1").arg(n));

    // Grid and axes: success rate 0–100 % every 20 %, the deadlines on a linear time axis.
    p.setFont(pixelFont(15));
    for (int k = 0; k <= 5; ++k) {
        const qreal y = plot.bottom() - plot.height() * k / 5;
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(kText);
        p.drawText(QRectF(plot.left() - 58, y - 10, 50, 20), Qt::AlignRight | Qt::AlignVCenter,
                   QStringLiteral("%1 %").arg(20 * k));
    }
    for (int d : deadlines) {
        const QPointF x = at(d, 0);
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(x.x(), plot.top()), QPointF(x.x(), plot.bottom()));
        p.setPen(kText);
        p.drawText(QRectF(x.x() - 24, plot.bottom() + 4, 48, 20), Qt::AlignCenter, QString::number(d));
    }
    p.setPen(QPen(kText, 1.5));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    p.drawLine(plot.bottomLeft(), plot.topLeft());
    p.setFont(pixelFont(16));
    p.drawText(QRectF(plot.left(), plot.bottom() + 26, plot.width(), 24), Qt::AlignCenter, QCoreApplication::translate("musb::doc", "deadline (min)"));
    p.save();
    p.translate(frame.left() + 16, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -12, plot.height(), 24), Qt::AlignCenter, QCoreApplication::translate("musb::doc", "success rate"));
    p.restore();

    for (const std::string &strategy : m_result.options.strategies) {
        const QColor colour = ExperimentChart::strategyColour(strategy);
        QPainterPath line;
        std::vector<QPointF> points;
        bool first = true;
        for (const ExperimentCell &c : m_result.cells) {
            if (c.strategy != strategy || c.n != n)
                continue;
            const QPointF q = at(c.deadlineMin, c.successRate);
            first ? line.moveTo(q) : line.lineTo(q);
            first = false;
            points.push_back(q);
            p.setPen(QPen(colour, 1.5));
            const QPointF lo = at(c.deadlineMin, std::max(0.0, c.successRate - c.successRateSe));
            const QPointF hi = at(c.deadlineMin, std::min(1.0, c.successRate + c.successRateSe));
            p.drawLine(lo, hi);
            p.drawLine(lo - QPointF(5, 0), lo + QPointF(5, 0));
            p.drawLine(hi - QPointF(5, 0), hi + QPointF(5, 0));
        }
        p.setPen(QPen(colour, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(line);
        p.setBrush(colour);
        p.setPen(QPen(Qt::white, 1.5));
        for (const QPointF &q : points)
            p.drawEllipse(q, 5, 5);
    }
}

void ExperimentChart::paintLegend(QPainter &p, const QRectF &frame) const
{
    p.setFont(pixelFont(17));
    const QFontMetricsF metrics(p.font());
    qreal x = frame.left() + 90;
    for (const std::string &strategy : m_result.options.strategies) {
        const QColor colour = ExperimentChart::strategyColour(strategy);
        const qreal y = frame.center().y();
        p.setPen(QPen(colour, 4, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(x, y), QPointF(x + 36, y));
        p.setPen(kText);
        const QString name = QString::fromStdString(strategy);
        p.drawText(QPointF(x + 44, y + metrics.ascent() / 2 - 2), name);
        x += 44 + metrics.horizontalAdvance(name) + 40;
    }
}

bool ExperimentChart::writePng(const QString &path, QString *error) const
{
    const QSizeF scene = sceneSize();
    return writePngImage(pixelSize(scene), [&](QPainter &p, const QRectF &) { paint(p, QRectF(QPointF(0, 0), scene)); },
                         path, error);
}

} // namespace musb::doc
