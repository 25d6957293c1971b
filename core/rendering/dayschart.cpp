#include "rendering/dayschart.h"

#include <QCoreApplication>
#include <QLocale>

#include "rendering/experimentchart.h"
#include "rendering/painting.h"
#include "rendering/pngimage.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace musb::doc {

namespace {

constexpr qreal kPanelWidth = 520;
constexpr qreal kPanelHeight = 380;
constexpr qreal kMargin = 24;
constexpr qreal kTitleHeight = 48;
constexpr qreal kLegendHeight = 44;
const QColor kText(0x22, 0x22, 0x22);
const QColor kGrid(0xdd, 0xdd, 0xdd);

/// A learner's two runs share its colour; the learning one is solid, the other dashed.
QPen linePen(const std::string &strategy, const std::vector<std::string> &learners, qreal width)
{
    const bool learned = isLearnedName(strategy);
    const std::string base = strategyOfRow(strategy);
    const bool learner = std::find(learners.begin(), learners.end(), base) != learners.end();
    QPen pen(ExperimentChart::strategyColour(base), width, learner && !learned ? Qt::DashLine : Qt::SolidLine,
             Qt::RoundCap, Qt::RoundJoin);
    return pen;
}

} // namespace

QSizeF DaysChart::sceneSize() const
{
    return {2 * kMargin + kPanelWidth * qreal(std::max<size_t>(1, m_result.options.grid.ns.size())),
            kTitleHeight + 2 * kPanelHeight + kLegendHeight};
}

void DaysChart::paint(QPainter &p, const QRectF &target) const
{
    const QSizeF scene = sceneSize();
    const qreal s = std::min(target.width() / scene.width(), target.height() / scene.height());
    p.save();
    p.translate(target.left() + (target.width() - scene.width() * s) / 2, target.top() + (target.height() - scene.height() * s) / 2);
    p.scale(s, s);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(QRectF(QPointF(0, 0), scene), Qt::white);
    p.setPen(kText);
    p.setFont(pixelFont(20, true));
    const QString title = m_title.isEmpty()
        ? QCoreApplication::translate("musb::doc", "Day by day in a home that learns: mean success and censored time, %1 runs a cell").arg(m_result.options.grid.runs)
        : m_title;
    p.drawText(QRectF(kMargin, 0, scene.width() - 2 * kMargin, kTitleHeight), Qt::AlignVCenter | Qt::AlignLeft | Qt::TextWordWrap, title);
    const std::vector<int> &ns = m_result.options.grid.ns;
    for (size_t i = 0; i < ns.size(); ++i)
        for (int row = 0; row < 2; ++row)
            paintPanel(p, QRectF(kMargin + qreal(i) * kPanelWidth, kTitleHeight + row * kPanelHeight, kPanelWidth, kPanelHeight),
                       ns[i], row == 0);
    // The legend: every strategy as its line.
    p.setFont(pixelFont(16));
    const QFontMetricsF metrics(p.font());
    qreal x = kMargin + 80;
    const qreal y = scene.height() - kLegendHeight / 2;
    for (const std::string &strategy : m_result.strategies) {
        p.setPen(linePen(strategy, m_result.options.learners, 4));
        p.drawLine(QPointF(x, y), QPointF(x + 36, y));
        p.setPen(kText);
        const QString name = QString::fromStdString(strategy);
        p.drawText(QPointF(x + 44, y + metrics.ascent() / 2 - 2), name);
        x += 44 + metrics.horizontalAdvance(name) + 36;
    }
    p.restore();
}

void DaysChart::paintPanel(QPainter &p, const QRectF &frame, int n, bool success) const
{
    const int days = int(m_result.days.size());
    double maxY = 1;
    if (!success) {
        maxY = 1;
        for (const DayResult &d : m_result.days)
            for (const Table2Row &r : d.rows)
                if (r.n == n && std::isfinite(r.censoredTimeMin))
                    maxY = std::max(maxY, r.censoredTimeMin);
        maxY = std::ceil(maxY / 5) * 5;
    }
    const QRectF plot(frame.left() + 80, frame.top() + 40, frame.width() - 104, frame.height() - 96);
    const auto at = [&](int day, double v) {
        const qreal x = days > 1 ? plot.left() + plot.width() * (day - 1) / (days - 1) : plot.center().x();
        return QPointF(x, plot.bottom() - plot.height() * std::clamp(v / maxY, 0.0, 1.0));
    };
    p.setFont(pixelFont(17, true));
    p.setPen(kText);
    p.drawText(QRectF(plot.left(), frame.top(), plot.width(), 34), Qt::AlignCenter,
               success ? QCoreApplication::translate("musb::doc", "N = %1: mean success").arg(n) : QCoreApplication::translate("musb::doc", "N = %1: censored time to find (min)").arg(n));
    p.setFont(pixelFont(14));
    for (int k = 0; k <= 5; ++k) {
        const qreal yy = plot.bottom() - plot.height() * k / 5;
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(plot.left(), yy), QPointF(plot.right(), yy));
        p.setPen(kText);
        const QString label = success ? QStringLiteral("%1 %").arg(20 * k) : QLocale().toString(maxY * k / 5, 'f', 0);
        p.drawText(QRectF(plot.left() - 58, yy - 10, 50, 20), Qt::AlignRight | Qt::AlignVCenter, label);
    }
    for (int d = 1; d <= days; ++d) {
        const QPointF xx = at(d, 0);
        p.setPen(kText);
        if (days <= 16 || d % 2 == 1)
            p.drawText(QRectF(xx.x() - 16, plot.bottom() + 4, 32, 20), Qt::AlignCenter, QString::number(d));
    }
    p.setPen(QPen(kText, 1.5));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    p.drawLine(plot.bottomLeft(), plot.topLeft());
    p.setFont(pixelFont(15));
    p.drawText(QRectF(plot.left(), plot.bottom() + 24, plot.width(), 22), Qt::AlignCenter, QCoreApplication::translate("musb::doc", "day"));
    for (const std::string &strategy : m_result.strategies) {
        QPainterPath line;
        bool first = true;
        for (int d = 0; d < days; ++d) {
            const Table2Row *r = m_result.days[size_t(d)].row(strategy, n);
            const double v = r ? (success ? r->successRate : r->censoredTimeMin) : NAN;
            if (!std::isfinite(v))
                continue;
            const QPointF q = at(d + 1, v);
            first ? line.moveTo(q) : line.lineTo(q);
            first = false;
        }
        p.setPen(linePen(strategy, m_result.options.learners, 2.5));
        p.setBrush(Qt::NoBrush);
        p.drawPath(line);
    }
}

bool DaysChart::writePng(const QString &path, QString *error) const
{
    const QSizeF scene = sceneSize();
    return writePngImage(pixelSize(scene), [&](QPainter &p, const QRectF &) { paint(p, QRectF(QPointF(0, 0), scene)); }, path,
                         error);
}

} // namespace musb::doc
