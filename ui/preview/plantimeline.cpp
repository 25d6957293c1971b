#include "plantimeline.h"

#include "assignchanged.h"
#include "localeformat.h"

#include "rendering/painting.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace musb::ui {

namespace {
QString hhmm(Seconds t) { return localeformat::timeOfDay(t); }

// The tick step leaving `spacing` pixels or more per label.
int tickMinutes(Seconds span, qreal width, qreal spacing)
{
    for (int m : {1, 2, 5, 10, 15, 20, 30, 60, 120})
        if (span / (m * 60.0) <= width / spacing)
            return m;
    return 240;
}
} // namespace

PlanTimeline::PlanTimeline(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("PlanTimeline"));
    setMouseTracking(false);
    setCursor(Qt::PointingHandCursor);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void PlanTimeline::setSnapshot(const SnapshotPtr &snapshot)
{
    m_snapshot = snapshot;
    m_sequences = snapshot && snapshot->plan ? doc::planSequences(*snapshot->plan) : std::vector<doc::PlanSequence>{};
    update();
}

void PlanTimeline::setTime(Seconds t)
{
    if (assignChanged(m_time, t))
        update();
}

QSize PlanTimeline::sizeHint() const { return QSize(600, 2 * fontMetrics().height() + 34); }
QSize PlanTimeline::minimumSizeHint() const { return QSize(200, sizeHint().height()); }

QRectF PlanTimeline::barRect() const { return QRectF(8, 4, width() - 16, fontMetrics().height() + 14); }
Seconds PlanTimeline::start() const { return m_snapshot ? m_snapshot->query.start : 0; }
Seconds PlanTimeline::end() const { return m_snapshot ? std::max(start() + 1, m_snapshot->query.deadline) : 1; }

Seconds PlanTimeline::timeAt(qreal x) const
{
    const QRectF bar = barRect();
    return std::clamp(start() + (x - bar.left()) / bar.width() * (end() - start()), start(), end());
}

qreal PlanTimeline::xAt(Seconds t) const
{
    const QRectF bar = barRect();
    return bar.left() + (t - start()) / (end() - start()) * bar.width();
}

QString PlanTimeline::label(const doc::PlanSequence &s, bool longForm, bool named) const
{
    const Floor &floor = m_snapshot->pre->floor();
    const Home &home = m_snapshot->pre->home();
    auto name = [&](RegionIndex r) {
        const Region &region = home.regions[size_t(r)];
        return QString::fromStdString(!region.name.empty() ? region.name : floor.regionId(r));
    };
    const QString when = tr("%1–%2").arg(hhmm(s.start), hhmm(s.end));
    if (s.connector >= 0 && s.connector < int(home.connectors.size())) { // a lift ride
        const Connector &c = home.connectors[size_t(s.connector)];
        const QString lift = QString::fromStdString(c.name.empty() ? c.id : c.name);
        const QString to = QString::fromStdString(home.levelName(s.to >= 0 ? floor.level(s.to) : 0));
        return longForm ? tr("%1 → %2, %3").arg(lift, to, when) : tr("%1 → %2").arg(lift, to);
    }
    if (!longForm)
        return doc::sequencePlace(s, &home, floor, named);
    switch (s.kind) {
    case ActionKind::Drive: return tr("drive %1 → %2, %3").arg(name(s.region), name(s.to), when);
    case ActionKind::Search: return tr("search %1, %2%3").arg(name(s.region), when, s.isCut() ? tr(" (cut at the deadline)") : QString());
    case ActionKind::Rest: return tr("rest in %1, %2").arg(name(s.region), when);
    }
    return {};
}

const doc::PlanSequence *PlanTimeline::sequenceAt(qreal x) const
{
    const Seconds t = timeAt(x);
    for (const doc::PlanSequence &s : m_sequences)
        if (s.start <= t && t < s.end)
            return &s;
    return m_sequences.empty() ? nullptr : &m_sequences.back();
}

void PlanTimeline::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const QRectF bar = barRect();
    const QFontMetricsF fm(font());
    if (m_sequences.empty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(bar, Qt::AlignCenter, tr("No plan to show yet: choose residents to find in the Search panel."));
        return;
    }
    for (const doc::PlanSequence &s : m_sequences) {
        const QRectF r(QPointF(xAt(s.start), bar.top()), QPointF(xAt(s.end), bar.bottom()));
        p.setPen(QPen(Qt::white, 1));
        p.setBrush(s.connector >= 0 ? QColor(150, 120, 220) : doc::palette::action(s.kind));
        p.drawRect(r);
        // The room's name where it fits the bar, else its short id (the tooltip names it).
        QString text = label(s, false, true);
        if (fm.horizontalAdvance(text) + 6 >= r.width())
            text = label(s, false);
        if (fm.horizontalAdvance(text) + 6 < r.width()) {
            p.setPen(QColor(20, 20, 20));
            p.drawText(r, Qt::AlignCenter, text);
        }
    }
    p.setPen(QPen(QColor(80, 80, 80), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);
    const Seconds span = end() - start();
    // 70 px a label, more for the wider times of some locales ("12:55 PM").
    const qreal spacing = std::max<qreal>(70, fm.horizontalAdvance(hhmm(12 * 3600 + 55 * 60)) + 30);
    const int tick = tickMinutes(span, bar.width(), spacing) * 60;
    p.setPen(palette().color(QPalette::Text));
    for (Seconds t = std::ceil(start() / tick) * tick; t <= end() + 1e-6; t += tick) {
        const qreal x = xAt(t);
        p.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 5));
        const QString text = hhmm(t);
        const qreal w = fm.horizontalAdvance(text);
        p.drawText(QPointF(std::clamp(x - w / 2, bar.left(), bar.right() - w), bar.bottom() + 6 + fm.ascent()), text);
    }
    const qreal x = xAt(m_time);
    p.setPen(QPen(doc::palette::now, 2.5));
    p.drawLine(QPointF(x, bar.top() - 3), QPointF(x, bar.bottom() + 3));
}

void PlanTimeline::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && m_snapshot)
        emit timeRequested(timeAt(event->position().x()));
}

void PlanTimeline::mouseMoveEvent(QMouseEvent *event)
{
    if ((event->buttons() & Qt::LeftButton) && m_snapshot)
        emit timeRequested(timeAt(event->position().x()));
}

bool PlanTimeline::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        if (const doc::PlanSequence *s = m_snapshot ? sequenceAt(help->pos().x()) : nullptr)
            QToolTip::showText(help->globalPos(), label(*s, true), this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(event);
}

} // namespace musb::ui
