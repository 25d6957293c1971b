#include "scheduleconflict.h"

#include "model/recurrence.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>

namespace musb::doc {

namespace {

// lupdate files the tr("…") calls here under the enclosing namespace's context: look them up there.
QString tr(const char *text)
{
    return QCoreApplication::translate("musb::doc", text);
}

QString hhmm(musb::Seconds t)
{
    const int minutes = static_cast<int>(t / 60 + 0.5);
    return QStringLiteral("%1:%2").arg(minutes / 60, 2, 10, QLatin1Char('0')).arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

/// When both items apply: a text for the message, or empty if they never share a date.
QString commonDates(const musb::ScheduleItem &x, const musb::ScheduleItem &y)
{
    if (x.date && y.date)
        return *x.date == *y.date ? QString::fromStdString(x.date->toString()) : QString();
    if (x.date || y.date) {
        const musb::ScheduleItem &dated = x.date ? x : y;
        const musb::ScheduleItem &recurring = x.date ? y : x;
        return recursOn(recurring, dated.date->weekday()) ? QString::fromStdString(dated.date->toString())
                                                          : QString();
    }
    if (x.days.empty() && y.days.empty())
        return tr("every day");
    QStringList shared;
    for (int d = 0; d < 7; ++d) {
        const auto day = static_cast<musb::Weekday>(d);
        if (recursOn(x, day) && recursOn(y, day))
            shared << QString::fromUtf8(musb::weekdayName(day).data());
    }
    return shared.join(QStringLiteral(", "));
}

} // namespace

std::optional<QString> scheduleConflict(const musb::Resident &resident,
                                        const musb::ScheduleItem &candidate, int ignoreIndex)
{
    if (!(candidate.start < candidate.end))
        return tr("the appointment must end after it starts");
    if (candidate.start < 0 || candidate.end > musb::kDaySeconds)
        return tr("the appointment must lie inside the day");
    for (size_t i = 0; i < resident.schedule.size(); ++i) {
        if (static_cast<int>(i) == ignoreIndex)
            continue;
        const musb::ScheduleItem &other = resident.schedule[i];
        if (!(candidate.start < other.end && other.start < candidate.end))
            continue;
        const QString when = commonDates(candidate, other);
        if (when.isEmpty())
            continue;
        return tr("it overlaps “%1” (%2–%3) of %4 on %5")
            .arg(QString::fromStdString(other.title), hhmm(other.start), hhmm(other.end),
                 QString::fromStdString(resident.name), when);
    }
    return std::nullopt;
}

QString recurrenceText(const musb::ScheduleItem &item)
{
    if (item.date)
        return QString::fromStdString(item.date->toString());
    if (item.days.empty())
        return tr("daily");
    QStringList days;
    for (musb::Weekday d : item.days)
        days << QString::fromUtf8(musb::weekdayName(d).data());
    return days.join(QStringLiteral(", "));
}

} // namespace musb::doc
