#include "calendarentry.h"

namespace musb::calendar {

QString CalendarEntry::when() const
{
    if (kind == Kind::Absence)
        return from == to ? QString::fromStdString(from.toString())
                          : QString::fromStdString(from.toString() + "…" + to.toString());
    if (date)
        return QString::fromStdString(date->toString());
    if (days.empty())
        return QStringLiteral("daily");
    QStringList list;
    for (const Weekday d : days)
        list << QString::fromUtf8(weekdayName(d).data());
    return list.join(u' ');
}

QString Problem::text() const
{
    QString line = file.isEmpty() ? QString() : file + QStringLiteral(": ");
    if (!summary.isEmpty() || !uid.isEmpty()) {
        line += QStringLiteral("“%1”").arg(summary);
        if (!date.isEmpty())
            line += QStringLiteral(" on ") + date;
        if (!uid.isEmpty())
            line += QStringLiteral(" (UID %1)").arg(uid);
        line += QStringLiteral(": ");
    }
    return line + message;
}

} // namespace musb::calendar
