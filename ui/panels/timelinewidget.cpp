#include "timelinewidget.h"

#include "canvas/regionitem.h"
#include "editing/changeappointment.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "document/scheduleconflict.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <cmath>

namespace musb::ui {

namespace {
constexpr int kMargin = 8;
constexpr int kAxis = 20;
constexpr int kEdge = 6; ///< pixels at a block's ends that resize rather than move

musb::Seconds onGrid(musb::Seconds t)
{
    return std::round(t / TimelineWidget::kGrid) * TimelineWidget::kGrid;
}

QString hhmm(musb::Seconds t)
{
    const int m = static_cast<int>(std::lround(t / 60));
    return QStringLiteral("%1:%2").arg(m / 60, 2, 10, QLatin1Char('0')).arg(m % 60, 2, 10, QLatin1Char('0'));
}
} // namespace

TimelineWidget::TimelineWidget(doc::EditorDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumHeight(70);
    connect(m_doc, &doc::EditorDocument::changed, this, qOverload<>(&QWidget::update));
}

void TimelineWidget::setResident(int index)
{
    m_resident = index;
    m_drag = Drag::None;
    update();
}

void TimelineWidget::setDate(const musb::Date &date)
{
    m_date = date;
    update();
}

const musb::Resident *TimelineWidget::currentResident() const
{
    const auto &residents = m_doc->home().residents;
    return m_resident >= 0 && m_resident < static_cast<int>(residents.size()) ? &residents[static_cast<size_t>(m_resident)]
                                                                             : nullptr;
}

int TimelineWidget::xForTime(musb::Seconds t) const
{
    const double w = width() - 2 * kMargin;
    return kMargin + static_cast<int>(std::lround((t - kFirst) / (kLast - kFirst) * w));
}

musb::Seconds TimelineWidget::timeForX(double x) const
{
    const double w = width() - 2 * kMargin;
    return kFirst + (x - kMargin) / w * (kLast - kFirst);
}

int TimelineWidget::blockY() const
{
    return kAxis + (height() - kAxis - 4) / 2;
}

QRect TimelineWidget::blockRect(const musb::ScheduleItem &item) const
{
    return QRect(QPoint(xForTime(item.start), kAxis + 2), QPoint(xForTime(item.end) - 1, height() - 5));
}

int TimelineWidget::itemAt(QPoint p) const
{
    const musb::Resident *r = currentResident();
    if (!r)
        return -1;
    for (size_t i = 0; i < r->schedule.size(); ++i)
        if (r->schedule[i].appliesOn(m_date) && blockRect(r->schedule[i]).adjusted(-2, 0, 2, 0).contains(p))
            return static_cast<int>(i);
    return -1;
}

QString TimelineWidget::toolTipAt(QPoint p) const
{
    const int i = itemAt(p);
    if (i < 0)
        return {};
    const musb::ScheduleItem &item = currentResident()->schedule[static_cast<size_t>(i)];
    const int region = m_doc->regionIndex(QString::fromStdString(item.region));
    const QString where = region >= 0 ? RegionItem::labelOf(m_doc->home().regions[static_cast<size_t>(region)])
                                      : QString::fromStdString(item.region);
    QStringList lines;
    if (!item.title.empty())
        lines << QString::fromStdString(item.title);
    lines << tr("%1–%2 in %3").arg(hhmm(item.start), hhmm(item.end), where)
          << (item.available ? tr("may be disturbed") : tr("not to be disturbed"));
    return lines.join(QLatin1Char('\n'));
}

bool TimelineWidget::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        if (const QString text = toolTipAt(help->pos()); !text.isEmpty())
            QToolTip::showText(help->globalPos(), text, this);
        else
            QToolTip::hideText();
        return true;
    }
    return QWidget::event(event);
}

void TimelineWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setPen(palette().color(QPalette::Mid));
    for (int h = 0; h <= 24; ++h) {
        const int x = xForTime(h * 3600.0);
        p.drawLine(x, kAxis - 4, x, height());
        if (h < 24 || x < width() - 20)
            p.drawText(QRect(x - 20, 0, 40, kAxis - 4), Qt::AlignCenter, QStringLiteral("%1:00").arg(h, 2, 10, QLatin1Char('0')));
    }
    const musb::Resident *r = currentResident();
    if (!r) {
        p.drawText(rect().adjusted(0, kAxis, 0, 0), Qt::AlignCenter, tr("Choose a resident to see their day."));
        return;
    }
    if (r->isAbsentOn(m_date)) {
        p.fillRect(rect().adjusted(kMargin, kAxis, -kMargin, 0), QBrush(QColor(150, 150, 150, 80), Qt::BDiagPattern));
        p.drawText(rect().adjusted(0, kAxis, 0, 0), Qt::AlignCenter, tr("%1 is absent on this date.").arg(QString::fromStdString(r->name)));
    }
    for (size_t i = 0; i < r->schedule.size(); ++i) {
        const musb::ScheduleItem &item = r->schedule[i];
        if (!item.appliesOn(m_date))
            continue;
        const QRect box = blockRect(item);
        const QColor fill = item.available ? QColor(120, 195, 125) : QColor(235, 125, 100);
        p.setPen(QPen(static_cast<int>(i) == m_item && m_drag != Drag::None ? Qt::black : fill.darker(150), 1));
        p.setBrush(fill);
        p.drawRoundedRect(box, 4, 4);
        // Elided lines: a 20-minute block still shows the start of its title; a line with room
        // for less than two letters is left out (a lone "…" says nothing: the tooltip says it all).
        p.setPen(Qt::black);
        const QFontMetrics fm = p.fontMetrics();
        const int w = box.width() - 6;
        const QStringList lines = {QString::fromStdString(item.title), hhmm(item.start) + QStringLiteral("–") + hhmm(item.end),
                                   QString::fromStdString(item.region)};
        int y = box.top() + 3;
        for (const QString &line : lines) {
            const QString shown = fm.elidedText(line, Qt::ElideRight, w);
            if (y + fm.height() > box.bottom() || (shown != line && shown.size() < 3)) // "P…" says nothing either
                break;
            p.drawText(QRect(box.left() + 3, y, w, fm.height()), Qt::AlignLeft, shown);
            y += fm.height();
        }
    }
}

void TimelineWidget::mousePressEvent(QMouseEvent *event)
{
    const QPoint at = event->position().toPoint();
    m_item = event->button() == Qt::LeftButton ? itemAt(at) : -1;
    if (m_item < 0)
        return;
    m_original = currentResident()->schedule[static_cast<size_t>(m_item)];
    const QRect box = blockRect(m_original);
    m_drag = at.x() <= box.left() + kEdge ? Drag::ResizeStart : at.x() >= box.right() - kEdge ? Drag::ResizeEnd : Drag::Move;
    m_pressX = at.x();
    m_mergeKey = doc::FeatureEdit::newMergeKey();
    m_lastRefusal.clear();
}

void TimelineWidget::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint at = event->position().toPoint();
    if (m_drag == Drag::None) {
        const int i = itemAt(at);
        if (i < 0) {
            setCursor(Qt::ArrowCursor);
            return;
        }
        const QRect box = blockRect(currentResident()->schedule[static_cast<size_t>(i)]);
        setCursor(at.x() <= box.left() + kEdge || at.x() >= box.right() - kEdge ? Qt::SizeHorCursor : Qt::OpenHandCursor);
        return;
    }
    const musb::Seconds dt = timeForX(at.x()) - timeForX(m_pressX);
    musb::ScheduleItem c = m_original;
    const musb::Seconds length = m_original.end - m_original.start;
    if (m_drag == Drag::Move) {
        c.start = std::clamp(onGrid(m_original.start + dt), 0.0, musb::kDaySeconds - length);
        c.end = c.start + length;
    } else if (m_drag == Drag::ResizeStart) {
        c.start = std::clamp(onGrid(m_original.start + dt), 0.0, m_original.end - kGrid);
    } else {
        c.end = std::clamp(onGrid(m_original.end + dt), m_original.start + kGrid, musb::kDaySeconds);
    }
    tryChange(c);
}

void TimelineWidget::tryChange(musb::ScheduleItem candidate)
{
    const musb::Resident *r = currentResident();
    if (const auto reason = doc::scheduleConflict(*r, candidate, m_item)) {
        if (*reason != m_lastRefusal)
            emit refused(tr("Refused: %1.").arg(*reason));
        m_lastRefusal = *reason;
        return;
    }
    m_lastRefusal.clear();
    m_doc->undoStack()->push(new doc::ChangeAppointment(m_doc, m_resident, m_item, std::move(candidate), m_mergeKey));
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent *)
{
    m_drag = Drag::None;
    m_mergeKey = -1;
    update();
}

void TimelineWidget::mouseDoubleClickEvent(QMouseEvent *event)
{
    m_drag = Drag::None;
    const int i = itemAt(event->position().toPoint());
    if (i >= 0)
        emit editRequested(i);
    else if (currentResident())
        emit addRequested(std::floor(timeForX(event->position().x()) / kGrid) * kGrid);
}

void TimelineWidget::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_drag != Drag::None) {
        // The original with the drag's merge key: the step becomes obsolete and disappears.
        if (m_doc->undoStack()->index() > 0)
            m_doc->undoStack()->push(new doc::ChangeAppointment(m_doc, m_resident, m_item, m_original, m_mergeKey));
        m_drag = Drag::None;
        update();
        return;
    }
    QWidget::keyPressEvent(event);
}

} // namespace musb::ui
