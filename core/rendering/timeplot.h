#pragma once
// Line plots over the time of day (the paper's Fig. 2): series of (time, value) painted with
// QPainter — axes in hh:mm, gridlines, a legend with the values at the cursor, a cursor line —
// for the studio's plots and for headless exports alike (QtGui only).

#include "model/types.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>

#include <optional>
#include <vector>

class QPainter;

namespace musb::doc {

/// One line of a TimePlot: x in seconds since midnight, y the value.
struct TimeSeries final
{
    QString name;
    QColor colour;
    Qt::PenStyle style = Qt::SolidLine;
    /// Each value holds until the next point (a planner step), instead of a straight line to it.
    bool steps = false;
    std::vector<QPointF> points; ///< by increasing x
    /// Optional, one per point: the segment from that point on is drawn faint and dotted (e.g.
    /// while the resident is not available).
    std::vector<bool> faint;

    /// The value at time t: the last point at or before t (steps), linear between points
    /// otherwise; nullopt outside the series.
    std::optional<double> valueAt(Seconds t) const;
};

/// A time-of-day line chart painted directly into a rectangle (fonts in pixels, not scaled).
class TimePlot final
{
public:
    void setTitle(const QString &title) { m_title = title; }
    const QString &title() const { return m_title; }
    void setValueLabel(const QString &label) { m_valueLabel = label; }
    /// Shown in the plot area when there is nothing to draw (e.g. "no plan yet").
    void setMessage(const QString &message) { m_message = message; }
    const QString &message() const { return m_message; }
    void setTimeRange(Seconds from, Seconds to);
    Seconds timeFrom() const { return m_from; }
    Seconds timeTo() const { return m_to; }
    void setCursor(std::optional<Seconds> t) { m_cursor = t; }
    std::optional<Seconds> cursor() const { return m_cursor; }
    void setFontPixelSize(int pixels) { m_fontPixels = pixels; }

    void addSeries(TimeSeries series) { m_series.push_back(std::move(series)); }
    const std::vector<TimeSeries> &series() const { return m_series; }

    void paint(QPainter &painter, const QRectF &target) const;
    /// PNG of size pixels; false and *error on failure.
    bool writePng(const QString &path, QSize size = {960, 440}, QString *error = nullptr) const;

    /// Where paint(…, target) puts the axes' inner rectangle (the legend takes the rows below).
    QRectF plotArea(const QRectF &target) const;
    /// The height of the title in paint(…, target): as many lines as it needs at that width.
    qreal titleHeight(const QRectF &target) const;
    /// The point of (t, value) in paint(…, target)'s coordinates.
    QPointF map(const QRectF &target, Seconds t, double value) const;
    /// The time under x in paint(…, target), clamped to the time range.
    Seconds timeAt(const QRectF &target, qreal x) const;

    /// Gridline times: whole multiples of a round step (1, 2, 5, 10, 15, 20, 30 min, 1, 2, 3, 6 h)
    /// inside [from, to], the smallest step giving at most maxTicks of them.
    static std::vector<Seconds> timeTicks(Seconds from, Seconds to, int maxTicks);
    /// "hh:mm" (24 h) of a time of day.
    static QString clockText(Seconds t);
    /// A readable colour per index for many series (Tableau 10, then again).
    static QColor paletteColour(int index);

private:
    double valueHigh() const;
    int legendRows(qreal width) const;
    void paintGrid(QPainter &p, const QRectF &target) const;
    void paintSeries(QPainter &p, const QRectF &target) const;
    void paintCursor(QPainter &p, const QRectF &target) const;
    void paintLegend(QPainter &p, const QRectF &target) const;
    QString legendText(const TimeSeries &s) const;

    QString m_title;
    QString m_valueLabel;
    QString m_message;
    Seconds m_from = 0;
    Seconds m_to = 3600;
    double m_low = 0; ///< the value axis, [0, 1] grown to the largest value drawn
    double m_high = 1;
    std::optional<Seconds> m_cursor;
    int m_fontPixels = 13;
    std::vector<TimeSeries> m_series;
};

} // namespace musb::doc
