#include "rendering/timeplot.h"

#include "rendering/painting.h"
#include "rendering/pngimage.h"
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>

namespace musb::doc {

namespace {

const QColor kText(0x22, 0x22, 0x22);
const QColor kGrid(0xdd, 0xdd, 0xdd);
const QColor kAxis(0x55, 0x55, 0x55);
const QColor kCursor(0xc0, 0x20, 0x20);
constexpr qreal kSwatch = 22;
constexpr qreal kEntryGap = 18;

/// A round step for the value axis giving about five intervals.
double valueStep(double span)
{
    const double raw = span / 5;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * magnitude >= raw - 1e-12)
            return m * magnitude;
    return 10 * magnitude;
}

} // namespace

std::optional<double> TimeSeries::valueAt(Seconds t) const
{
    if (points.empty() || t < points.front().x() || t > points.back().x())
        return std::nullopt;
    const auto after = std::upper_bound(points.begin(), points.end(), t,
                                        [](Seconds v, const QPointF &p) { return v < p.x(); });
    const QPointF &a = *(after - 1);
    if (steps || after == points.end() || after->x() <= a.x())
        return a.y();
    const double f = (t - a.x()) / (after->x() - a.x());
    return a.y() + f * (after->y() - a.y());
}

void TimePlot::setTimeRange(Seconds from, Seconds to)
{
    m_from = from;
    m_to = std::max(to, from + 1);
}

double TimePlot::valueHigh() const
{
    double high = m_high;
    for (const TimeSeries &s : m_series)
        for (const QPointF &p : s.points)
            high = std::max(high, p.y());
    return high;
}

QString TimePlot::clockText(Seconds t)
{
    const int minutes = int(std::lround(t / 60));
    return QStringLiteral("%1:%2").arg(minutes / 60, 2, 10, QLatin1Char('0')).arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

QColor TimePlot::paletteColour(int index)
{
    static const QColor kPalette[] = {{0x1f, 0x77, 0xb4}, {0xff, 0x7f, 0x0e}, {0x2c, 0xa0, 0x2c}, {0xd6, 0x27, 0x28},
                                      {0x94, 0x67, 0xbd}, {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}, {0x7f, 0x7f, 0x7f},
                                      {0xbc, 0xbd, 0x22}, {0x17, 0xbe, 0xcf}};
    return kPalette[index % 10];
}

std::vector<Seconds> TimePlot::timeTicks(Seconds from, Seconds to, int maxTicks)
{
    static const int kSteps[] = {60, 120, 300, 600, 900, 1200, 1800, 3600, 7200, 10800, 21600};
    std::vector<Seconds> ticks;
    for (int step : kSteps) {
        ticks.clear();
        for (double t = std::ceil(from / step - 1e-9) * step; t <= to + 1e-9; t += step)
            ticks.push_back(t);
        if (int(ticks.size()) <= std::max(1, maxTicks))
            break;
    }
    return ticks;
}

QString TimePlot::legendText(const TimeSeries &s) const
{
    if (!m_cursor)
        return s.name;
    const std::optional<double> v = s.valueAt(*m_cursor);
    return s.name + QStringLiteral("  ") + (v ? QLocale().toString(*v, 'f', 2) : QStringLiteral("–"));
}

int TimePlot::legendRows(qreal width) const
{
    if (m_series.empty())
        return 0;
    const QFontMetricsF fm(pixelFont(m_fontPixels));
    int rows = 1;
    qreal x = 0;
    for (const TimeSeries &s : m_series) {
        const qreal w = kSwatch + 6 + fm.horizontalAdvance(s.name + QStringLiteral("  0.00")) + kEntryGap;
        if (x > 0 && x + w > width) {
            ++rows;
            x = 0;
        }
        x += w;
    }
    return rows;
}

qreal TimePlot::titleHeight(const QRectF &target) const
{
    if (m_title.isEmpty())
        return 0;
    // A title wider than the plot wraps onto more lines instead of being cut at the edge.
    const QFontMetricsF fm(pixelFont(m_fontPixels + 1, true));
    const qreal width = std::max<qreal>(10, target.width() - 2 * m_fontPixels);
    const qreal wrapped = fm.boundingRect(QRectF(0, 0, width, 1e5), Qt::TextWordWrap, m_title).height();
    return std::max(m_fontPixels * 1.6 * 1.2, wrapped + m_fontPixels * 0.4);
}

QRectF TimePlot::plotArea(const QRectF &target) const
{
    const qreal line = m_fontPixels * 1.6;
    // The title, then room for the cursor's time label above the plot.
    const qreal top = target.top() + titleHeight(target) + m_fontPixels * 1.7;
    const qreal left = target.left() + m_fontPixels * 5.2;
    const qreal right = target.right() - m_fontPixels * 1.8;
    const qreal legend = legendRows(target.width() - m_fontPixels * 2) * line;
    const qreal bottom = target.bottom() - line * 1.3 - legend - m_fontPixels * 0.4;
    return QRectF(QPointF(left, top), QPointF(right, std::max(top + 10, bottom)));
}

QPointF TimePlot::map(const QRectF &target, Seconds t, double value) const
{
    const QRectF a = plotArea(target);
    const double high = m_low + (valueHigh() - m_low) * 1.04; // headroom: a line at the top stays visible
    return {a.left() + a.width() * (t - m_from) / (m_to - m_from),
            a.bottom() - a.height() * (value - m_low) / (high - m_low)};
}

Seconds TimePlot::timeAt(const QRectF &target, qreal x) const
{
    const QRectF a = plotArea(target);
    const double f = std::clamp((x - a.left()) / a.width(), 0.0, 1.0);
    return m_from + f * (m_to - m_from);
}

void TimePlot::paint(QPainter &p, const QRectF &target) const
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(target, Qt::white);
    if (!m_title.isEmpty()) {
        p.setPen(kText);
        p.setFont(pixelFont(m_fontPixels + 1, true));
        p.drawText(QRectF(target.left() + m_fontPixels, target.top(), target.width() - 2 * m_fontPixels, titleHeight(target)),
                   Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, m_title);
    }
    paintGrid(p, target);
    p.save();
    p.setClipRect(plotArea(target).adjusted(-2, -2, 2, 2));
    paintSeries(p, target);
    p.restore();
    paintCursor(p, target);
    paintLegend(p, target);
    p.restore();
}

void TimePlot::paintGrid(QPainter &p, const QRectF &target) const
{
    const QRectF a = plotArea(target);
    p.setFont(pixelFont(m_fontPixels));
    const QFontMetricsF fm(p.font());
    const double high = valueHigh();
    const double step = valueStep(high - m_low);
    for (double v = std::ceil(m_low / step - 1e-9) * step; v <= high + 1e-9; v += step) {
        const qreal y = map(target, m_from, v).y();
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
        p.setPen(kText);
        p.drawText(QRectF(a.left() - m_fontPixels * 3.4, y - fm.height() / 2, m_fontPixels * 3, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QLocale().toString(v, 'f', step < 0.1 ? 2 : 1));
    }
    const int maxTicks = int(a.width() / (fm.horizontalAdvance(QStringLiteral("00:00")) * 2.2));
    for (Seconds t : timeTicks(m_from, m_to, maxTicks)) {
        const qreal x = map(target, t, 0).x();
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(x, a.top()), QPointF(x, a.bottom()));
        p.setPen(kText);
        p.drawText(QRectF(x - 40, a.bottom() + 3, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop, clockText(t));
    }
    p.setPen(QPen(kAxis, 1.5));
    p.drawLine(a.bottomLeft(), a.bottomRight());
    p.drawLine(a.bottomLeft(), a.topLeft());
    if (!m_valueLabel.isEmpty()) {
        p.save();
        p.translate(target.left() + m_fontPixels * 0.9, a.center().y());
        p.rotate(-90);
        p.setPen(kText);
        p.drawText(QRectF(-a.height() / 2, -fm.height() / 2, a.height(), fm.height()), Qt::AlignCenter, m_valueLabel);
        p.restore();
    }
    if (m_series.empty() && !m_message.isEmpty()) {
        p.setPen(kAxis);
        p.setFont(pixelFont(m_fontPixels + 2));
        p.drawText(a, Qt::AlignCenter | Qt::TextWordWrap, m_message);
    }
}

void TimePlot::paintSeries(QPainter &p, const QRectF &target) const
{
    // Earlier series are drawn wider, so that one lying on another still shows at its edges.
    const int n = int(m_series.size());
    for (int k = 0; k < n; ++k) {
        const TimeSeries &s = m_series[size_t(k)];
        const qreal width = 2.2 + 1.2 * std::max(0, std::min(n, 3) - 1 - k);
        auto faintAt = [&s](size_t i) { return i < s.faint.size() && s.faint[i]; };
        // One path per run of segments alike (normal or faint), so that dash patterns run on.
        for (size_t first = 0; first + 1 < s.points.size();) {
            const bool faint = faintAt(first);
            QPainterPath path(map(target, s.points[first].x(), s.points[first].y()));
            size_t i = first + 1;
            for (; i < s.points.size(); ++i) {
                if (s.steps)
                    path.lineTo(map(target, s.points[i].x(), s.points[i - 1].y()));
                path.lineTo(map(target, s.points[i].x(), s.points[i].y()));
                if (i + 1 < s.points.size() && faintAt(i) != faint)
                    break; // the next run starts at point i
            }
            QColor colour = s.colour;
            if (faint)
                colour.setAlpha(120);
            p.setPen(QPen(colour, faint ? 2 : width, faint ? Qt::DotLine : s.style, Qt::FlatCap, Qt::RoundJoin));
            p.setBrush(Qt::NoBrush);
            p.drawPath(path);
            first = std::min(i, s.points.size() - 1);
        }
    }
}

void TimePlot::paintCursor(QPainter &p, const QRectF &target) const
{
    if (!m_cursor || *m_cursor < m_from || *m_cursor > m_to)
        return;
    const QRectF a = plotArea(target);
    const qreal x = map(target, *m_cursor, 0).x();
    p.setPen(QPen(kCursor, 2));
    p.drawLine(QPointF(x, a.top()), QPointF(x, a.bottom()));
    for (const TimeSeries &s : m_series)
        if (const std::optional<double> v = s.valueAt(*m_cursor)) {
            p.setPen(QPen(Qt::white, 1.5));
            p.setBrush(s.colour);
            p.drawEllipse(map(target, *m_cursor, *v), 4, 4);
        }
    p.setFont(pixelFont(m_fontPixels, true));
    const QFontMetricsF fm(p.font());
    const QString label = clockText(*m_cursor);
    const qreal w = fm.horizontalAdvance(label) + 10;
    const QRectF box(std::clamp(x - w / 2, a.left(), a.right() - w), a.top() - fm.height() - 2, w, fm.height() + 2);
    p.setPen(Qt::NoPen);
    p.setBrush(kCursor);
    p.drawRoundedRect(box, 3, 3);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, label);
}

void TimePlot::paintLegend(QPainter &p, const QRectF &target) const
{
    const QRectF a = plotArea(target);
    const qreal line = m_fontPixels * 1.6;
    p.setFont(pixelFont(m_fontPixels));
    const QFontMetricsF fm(p.font());
    const qreal left = target.left() + m_fontPixels;
    const qreal width = target.width() - m_fontPixels * 2;
    qreal x = left;
    qreal y = a.bottom() + line * 1.3;
    for (const TimeSeries &s : m_series) {
        const qreal w = kSwatch + 6 + fm.horizontalAdvance(s.name + QStringLiteral("  0.00")) + kEntryGap;
        if (x > left && x + w > left + width) {
            x = left;
            y += line;
        }
        p.setPen(QPen(s.colour, 3, s.style, Qt::FlatCap));
        p.drawLine(QPointF(x, y + line / 2), QPointF(x + kSwatch, y + line / 2));
        p.setPen(kText);
        p.drawText(QRectF(x + kSwatch + 6, y, w, line), Qt::AlignLeft | Qt::AlignVCenter, legendText(s));
        x += w;
    }
}

bool TimePlot::writePng(const QString &path, QSize size, QString *error) const
{
    return writePngImage(size, [this](QPainter &p, const QRectF &target) { paint(p, target); }, path, error);
}

} // namespace musb::doc
