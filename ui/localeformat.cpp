#include "localeformat.h"

#include "model/date.h"

#include <QDate>
#include <QDateEdit>
#include <QFontMetrics>
#include <QLocale>
#include <QTime>

#include <algorithm>
#include <cmath>

namespace musb::ui::localeformat {

namespace {

bool isCLocale(const QLocale &l) { return l.language() == QLocale::C; }

// The locale's short time format, with seconds after the minutes when asked for.
QString localeTimeFormat(Precision precision)
{
    const QLocale l;
    QString f = isCLocale(l) ? QStringLiteral("HH:mm") : l.timeFormat(QLocale::ShortFormat);
    if (precision == Precision::Seconds && !f.contains(u's'))
        f.replace(QStringLiteral("mm"), QStringLiteral("mm:ss"));
    return f;
}

// The locale's short date with a four-digit year (de_DE: dd.MM.yyyy).
QString localeDateFormat()
{
    const QLocale l;
    if (isCLocale(l))
        return QStringLiteral("yyyy-MM-dd");
    QString f = l.dateFormat(QLocale::ShortFormat);
    if (!f.contains(QStringLiteral("yyyy")))
        f.replace(QStringLiteral("yy"), QStringLiteral("yyyy"));
    return f;
}

} // namespace

QString timeOfDay(Seconds t, Precision precision)
{
    // QTime stops at 23:59:59; a deadline at midnight and anything odd keep the planner's form.
    if (!std::isfinite(t) || t < 0 || t >= 24 * 3600.0) {
        const QString s = QString::fromStdString(formatTimeOfDay(t));
        return precision == Precision::Minutes ? s.left(5) : s;
    }
    const long whole = std::min(std::lround(t), 24 * 3600L - 1); // as formatTimeOfDay rounds
    const QTime time = QTime(0, 0).addSecs(int(precision == Precision::Minutes ? whole / 60 * 60 : whole));
    return QLocale().toString(time, localeTimeFormat(precision));
}

QString number(double x, int decimals)
{
    return decimals < 0 ? QLocale().toString(x, 'g', QLocale::FloatingPointShortest) : QLocale().toString(x, 'f', decimals);
}

QString date(const QDate &d)
{
    return QLocale().toString(d, localeDateFormat());
}

QString date(const musb::Date &d)
{
    return date(QDate(d.year, d.month, d.day));
}

QString timeEditFormat()
{
    return localeTimeFormat(Precision::Minutes);
}

QString dateEditFormat()
{
    const QLocale l;
    return isCLocale(l) ? QStringLiteral("yyyy-MM-dd ddd") : QStringLiteral("ddd, ") + localeDateFormat();
}

void setDateEditFormat(QDateEdit *edit)
{
    edit->setDisplayFormat(dateEditFormat());
    // QDateEdit sizes itself for its minimum and maximum dates ("Thu, 9/14/1752"), which can be
    // narrower than a two-digit month and day: it then cut "Thu, 12/17/2026".
    const QFontMetrics fm = edit->fontMetrics();
    auto width = [&](QDate d) { return fm.horizontalAdvance(edit->locale().toString(d, edit->displayFormat())); };
    int widest = 0;
    for (int day = 21; day <= 27; ++day) // a week of two-digit days in a two-digit month
        widest = std::max(widest, width(QDate(2026, 12, day)));
    const int sized = std::max(width(edit->minimumDate()), width(edit->maximumDate()));
    edit->setMinimumWidth(edit->sizeHint().width() + std::max(0, widest - sized));
}

} // namespace musb::ui::localeformat
