#include "icalendarreader.h"

#include <libical/ical.h>

#include <QCryptographicHash>
#include <QHash>

#include <algorithm>
#include <memory>

namespace musb::calendar {

namespace {

struct ComponentFree
{
    void operator()(icalcomponent *c) const { icalcomponent_free(c); }
};
using ComponentPtr = std::unique_ptr<icalcomponent, ComponentFree>;

/// A time of the home: its date and seconds since that day's midnight.
struct LocalTime
{
    Date date;
    Seconds seconds = 0;
};

icaltimezone *zoneNamed(const QString &name)
{
    if (name == u"UTC" || name == u"Etc/UTC" || name == u"Z")
        return icaltimezone_get_utc_timezone();
    return icaltimezone_get_builtin_timezone(name.toUtf8().constData());
}

QString text(const char *s)
{
    return s ? QString::fromUtf8(s).trimmed() : QString();
}

Weekday fromIcalWeekday(int day)
{
    return static_cast<Weekday>((day + 5) % 7); // libical: Sunday 1 … Saturday 7
}

Date dateOf(const icaltimetype &t)
{
    return Date{t.year, t.month, t.day};
}

/// The instant of t, a floating time read in the home's zone.
time_t instantOf(const icaltimetype &t, icaltimezone *home)
{
    return icaltime_as_timet_with_zone(t, t.zone ? t.zone : home);
}

LocalTime localOf(time_t instant, icaltimezone *home)
{
    const icaltimetype t = icaltime_from_timet_with_zone(instant, 0, home);
    return {dateOf(t), Seconds(t.hour * 3600 + t.minute * 60 + t.second)};
}

/// The same wall-clock fields as t on another date.
icaltimetype onDate(icaltimetype t, const Date &d)
{
    t.year = d.year;
    t.month = d.month;
    t.day = d.day;
    return t;
}

bool sameFields(const icaltimetype &a, const icaltimetype &b, bool dateOnly)
{
    return a.year == b.year && a.month == b.month && a.day == b.day
           && (dateOnly || (a.hour == b.hour && a.minute == b.minute && a.second == b.second));
}

/// Whether occurrence (in the rule's zone) is the time t names (EXDATE, RECURRENCE-ID).
bool namesOccurrence(const icaltimetype &t, const icaltimetype &occurrence, icaltimezone *home)
{
    if (t.is_date || occurrence.is_date)
        return sameFields(t, occurrence, true);
    if (icaltime_is_utc(t))
        return instantOf(occurrence, home) == icaltime_as_timet(t);
    return sameFields(t, occurrence, false);
}

/// One VEVENT with the overrides (RECURRENCE-ID) of the same UID.
struct EventGroup
{
    icalcomponent *master = nullptr;
    std::vector<icalcomponent *> overrides;
};

class ICalendarReader
{
public:
    ICalendarReader(QString fileName, icaltimezone *home, const ImportWindow &window)
        : m_file(std::move(fileName)), m_home(home), m_window(window)
    {
    }

    ReadResult read(const QByteArray &bytes);

private:
    void readGroup(const QString &uid, const EventGroup &group);
    /// Fills who/where/what of e; false (with a problem) when the event cannot be read.
    bool describe(icalcomponent *e, const QString &uid, CalendarEntry &entry);
    bool times(icalcomponent *e, CalendarEntry &entry, icaltimetype &start, icaltimetype &end);
    void single(icalcomponent *e, CalendarEntry entry, const icaltimetype &start, const icaltimetype &end);
    void recurring(const EventGroup &group, const CalendarEntry &entry, const icaltimetype &start,
                   const icaltimetype &end, const icalrecurrencetype &rule);
    bool asWeekdays(const EventGroup &group, CalendarEntry entry, const icaltimetype &start, time_t duration,
                    const icalrecurrencetype &rule);
    /// An appointment or absence starting at occurrence; false if it lies outside the window.
    bool addOccurrence(CalendarEntry entry, const icaltimetype &occurrence, time_t duration, long allDayDays);
    void problem(const CalendarEntry &entry, const QString &date, const QString &message,
                 Problem::Severity severity = Problem::Severity::Error);

    QString m_file;
    icaltimezone *m_home;
    ImportWindow m_window;
    ReadResult m_result;
};

ReadResult ICalendarReader::read(const QByteArray &bytes)
{
    if (!looksLikeICalendar(bytes)) {
        m_result.problems.push_back({Problem::Severity::Error, m_file, {}, {}, {},
                                     QStringLiteral("not an iCalendar file (it does not begin with BEGIN:VCALENDAR)")});
        return std::move(m_result);
    }
    const ComponentPtr root(icalparser_parse_string(bytes.constData()));
    if (!root) {
        m_result.problems.push_back({Problem::Severity::Error, m_file, {}, {}, {},
                                     QStringLiteral("not an iCalendar file (libical could not parse it)")});
        return std::move(m_result);
    }
    std::vector<icalcomponent *> calendars;
    if (icalcomponent_isa(root.get()) == ICAL_VCALENDAR_COMPONENT)
        calendars.push_back(root.get());
    else
        for (icalcomponent *c = icalcomponent_get_first_component(root.get(), ICAL_VCALENDAR_COMPONENT); c;
             c = icalcomponent_get_next_component(root.get(), ICAL_VCALENDAR_COMPONENT))
            calendars.push_back(c);
    if (calendars.empty()) {
        m_result.problems.push_back({Problem::Severity::Error, m_file, {}, {}, {},
                                     QStringLiteral("not an iCalendar file (no VCALENDAR)")});
        return std::move(m_result);
    }
    QHash<QString, EventGroup> groups;
    QStringList order;
    for (icalcomponent *cal : calendars) {
        for (icalcomponent *e = icalcomponent_get_first_component(cal, ICAL_VEVENT_COMPONENT); e;
             e = icalcomponent_get_next_component(cal, ICAL_VEVENT_COMPONENT)) {
            QString uid = text(icalcomponent_get_uid(e));
            if (uid.isEmpty()) // RFC 5545 requires one; derive a stable one so that re-import matches
                uid = QStringLiteral("no-uid-")
                      + QString::fromLatin1(QCryptographicHash::hash(QByteArray(icalcomponent_as_ical_string(e)),
                                                                     QCryptographicHash::Sha1).toHex().left(16));
            if (!groups.contains(uid))
                order << uid;
            EventGroup &g = groups[uid];
            if (icaltime_is_null_time(icalcomponent_get_recurrenceid(e)))
                g.master = g.master ? g.master : e;
            else
                g.overrides.push_back(e);
        }
    }
    for (const QString &uid : order)
        readGroup(uid, groups.value(uid));
    return std::move(m_result);
}

void ICalendarReader::problem(const CalendarEntry &entry, const QString &date, const QString &message,
                              Problem::Severity severity)
{
    m_result.problems.push_back({severity, m_file, entry.uid, entry.summary, date, message});
}

void ICalendarReader::readGroup(const QString &uid, const EventGroup &group)
{
    if (!group.master) { // overrides of a rule that is not in the file: each is an event of its own
        for (icalcomponent *o : group.overrides) {
            CalendarEntry entry;
            icaltimetype start, end;
            if (icalcomponent_get_status(o) != ICAL_STATUS_CANCELLED && describe(o, uid, entry)
                && times(o, entry, start, end))
                single(o, entry, start, end);
        }
        return;
    }
    CalendarEntry entry;
    if (!describe(group.master, uid, entry))
        return;
    if (icalcomponent_get_status(group.master) == ICAL_STATUS_CANCELLED) {
        m_result.cancelled << uid;
        return;
    }
    icaltimetype start, end;
    if (!times(group.master, entry, start, end))
        return;
    icalproperty *rrule = icalcomponent_get_first_property(group.master, ICAL_RRULE_PROPERTY);
    const bool hasRdate = icalcomponent_get_first_property(group.master, ICAL_RDATE_PROPERTY) != nullptr;
    if (!rrule && !hasRdate) {
        single(group.master, entry, start, end);
        return;
    }
    icalrecurrencetype rule = rrule ? icalproperty_get_rrule(rrule) : icalrecurrencetype{};
    if (!rrule)
        rule.freq = ICAL_NO_RECURRENCE;
    if (rrule && icalcomponent_get_next_property(group.master, ICAL_RRULE_PROPERTY)) {
        problem(entry, entry.when(), QStringLiteral("has more than one RRULE, which the home's schedule cannot hold"));
        return;
    }
    recurring(group, entry, start, end, rule);
    for (icalcomponent *o : group.overrides) {
        if (icalcomponent_get_status(o) == ICAL_STATUS_CANCELLED)
            continue;
        CalendarEntry moved;
        icaltimetype s, e;
        if (describe(o, uid, moved) && times(o, moved, s, e))
            single(o, moved, s, e);
    }
}

bool ICalendarReader::describe(icalcomponent *e, const QString &uid, CalendarEntry &entry)
{
    entry.uid = uid;
    entry.summary = text(icalcomponent_get_summary(e));
    entry.location = text(icalcomponent_get_location(e));
    for (icalproperty *p = icalcomponent_get_first_property(e, ICAL_ATTENDEE_PROPERTY); p;
         p = icalcomponent_get_next_property(e, ICAL_ATTENDEE_PROPERTY)) {
        QString address = text(icalproperty_get_attendee(p));
        if (address.startsWith(QLatin1String("mailto:"), Qt::CaseInsensitive))
            address = address.mid(7);
        if (!address.isEmpty())
            entry.emails << address.toLower();
        if (icalparameter *cn = icalproperty_get_first_parameter(p, ICAL_CN_PARAMETER))
            if (const QString name = text(icalparameter_get_cn(cn)); !name.isEmpty())
                entry.names << name;
    }
    for (icalproperty *p = icalcomponent_get_first_property(e, ICAL_CATEGORIES_PROPERTY); p;
         p = icalcomponent_get_next_property(e, ICAL_CATEGORIES_PROPERTY))
        for (const QString &c : text(icalproperty_get_categories(p)).split(u',', Qt::SkipEmptyParts))
            entry.categories << c.trimmed();
    bool reason = false;
    for (icalproperty *p = icalcomponent_get_first_property(e, ICAL_X_PROPERTY); p;
         p = icalcomponent_get_next_property(e, ICAL_X_PROPERTY)) {
        const QString name = text(icalproperty_get_x_name(p)).toUpper();
        const QString value = text(icalproperty_get_x(p));
        if (name == u"X-MUSB-RESIDENT")
            entry.residents << value;
        else if (name == u"X-MUSB-REGION")
            entry.region = value;
        else if (name == u"X-MUSB-AVAILABLE")
            entry.available = value.compare(QLatin1String("TRUE"), Qt::CaseInsensitive) == 0;
        else if (name == u"X-MUSB-REASON") {
            reason = true;
            entry.summary = value;
        }
    }
    // Our own export of an absence without a reason (libical drops empty values).
    if (!entry.residents.isEmpty() && !reason && icalcomponent_get_dtstart(e).is_date)
        entry.summary.clear();
    return true;
}

bool ICalendarReader::times(icalcomponent *e, CalendarEntry &entry, icaltimetype &start, icaltimetype &end)
{
    start = icalcomponent_get_dtstart(e);
    const QString rawDate = icaltime_is_null_time(start) ? QString()
                                                         : QString::fromStdString(dateOf(start).toString());
    if (icaltime_is_null_time(start)) {
        problem(entry, {}, QStringLiteral("has no DTSTART"));
        return false;
    }
    for (const icalproperty_kind kind : {ICAL_DTSTART_PROPERTY, ICAL_DTEND_PROPERTY}) {
        icalproperty *p = icalcomponent_get_first_property(e, kind);
        icalparameter *tzid = p ? icalproperty_get_first_parameter(p, ICAL_TZID_PARAMETER) : nullptr;
        if (!tzid)
            continue;
        const icaltimetype t = kind == ICAL_DTSTART_PROPERTY ? start : icalcomponent_get_dtend(e);
        const QString zone = text(icalparameter_get_tzid(tzid));
        if (t.zone && !m_result.zones.contains(zone))
            m_result.zones << zone;
        if (!t.zone) {
            problem(entry, rawDate, QStringLiteral("names the unknown time zone “%1” (no VTIMEZONE in the file, "
                                                   "and not an IANA name)").arg(text(icalparameter_get_tzid(tzid))));
            return false;
        }
    }
    end = icalcomponent_get_dtend(e);
    if (icaltime_is_null_time(end)) {
        if (start.is_date) {
            end = start;
            icaltime_adjust(&end, 1, 0, 0, 0);
        } else {
            problem(entry, rawDate, QStringLiteral("has neither DTEND nor DURATION"));
            return false;
        }
    }
    if (start.is_date != end.is_date) {
        problem(entry, rawDate, QStringLiteral("mixes a date and a date-time in DTSTART and DTEND"));
        return false;
    }
    if (start.is_date ? !(dateOf(start) < dateOf(end)) : !(instantOf(start, m_home) < instantOf(end, m_home))) {
        problem(entry, rawDate, QStringLiteral("ends before it starts"));
        return false;
    }
    entry.kind = start.is_date ? CalendarEntry::Kind::Absence : CalendarEntry::Kind::Appointment;
    return true;
}

bool ICalendarReader::addOccurrence(CalendarEntry entry, const icaltimetype &occurrence, time_t duration,
                                    long allDayDays)
{
    if (occurrence.is_date) {
        entry.from = dateOf(occurrence);
        entry.to = Date::fromDaysSinceEpoch(entry.from.daysSinceEpoch() + allDayDays - 1);
        if (m_window.last() < entry.from || entry.to < m_window.from)
            return false;
        m_result.entries.push_back(std::move(entry));
        return true;
    }
    const time_t begin = instantOf(occurrence, m_home);
    const LocalTime s = localOf(begin, m_home);
    const LocalTime e = localOf(begin + duration, m_home);
    if (!m_window.contains(s.date))
        return false;
    const QString date = QString::fromStdString(s.date.toString());
    Seconds endSeconds = e.seconds;
    if (!(e.date == s.date) && !(e.seconds == 0 && e.date.daysSinceEpoch() == s.date.daysSinceEpoch() + 1)) {
        problem(entry, date, QStringLiteral("runs past midnight in the home's time; a schedule item lies inside one day "
                                            "(make it an all-day event to mark an absence)"));
        return true;
    }
    if (!(e.date == s.date))
        endSeconds = kDaySeconds;
    entry.start = s.seconds;
    entry.end = endSeconds;
    entry.date = s.date;
    m_result.entries.push_back(std::move(entry));
    return true;
}

void ICalendarReader::single(icalcomponent *, CalendarEntry entry, const icaltimetype &start, const icaltimetype &end)
{
    const long days = start.is_date ? dateOf(end).daysSinceEpoch() - dateOf(start).daysSinceEpoch() : 0;
    const time_t duration = start.is_date ? 0 : instantOf(end, m_home) - instantOf(start, m_home);
    if (!addOccurrence(std::move(entry), start, duration, days))
        ++m_result.outsideWindow;
}

void ICalendarReader::recurring(const EventGroup &group, const CalendarEntry &entry, const icaltimetype &start,
                                const icaltimetype &end, const icalrecurrencetype &rule)
{
    const QString firstDate = QString::fromStdString(dateOf(start).toString());
    if (rule.freq == ICAL_SECONDLY_RECURRENCE || rule.freq == ICAL_MINUTELY_RECURRENCE
        || rule.freq == ICAL_HOURLY_RECURRENCE) {
        problem(entry, firstDate, QStringLiteral("repeats %1, which the home's schedule cannot hold (items recur by day)")
                                      .arg(QString::fromUtf8(icalrecur_freq_to_string(rule.freq)).toLower()));
        return;
    }
    const long allDayDays = start.is_date ? dateOf(end).daysSinceEpoch() - dateOf(start).daysSinceEpoch() : 0;
    const time_t duration = start.is_date ? 0 : instantOf(end, m_home) - instantOf(start, m_home);
    if (!start.is_date && asWeekdays(group, entry, start, duration, rule))
        return;

    std::vector<icaltimetype> exdates;
    for (icalproperty *p = icalcomponent_get_first_property(group.master, ICAL_EXDATE_PROPERTY); p;
         p = icalcomponent_get_next_property(group.master, ICAL_EXDATE_PROPERTY))
        exdates.push_back(icalproperty_get_exdate(p));
    std::vector<icaltimetype> moved;
    for (icalcomponent *o : group.overrides)
        moved.push_back(icalcomponent_get_recurrenceid(o));
    const auto excluded = [&](const icaltimetype &occurrence) {
        const auto names = [&](const icaltimetype &t) { return namesOccurrence(t, occurrence, m_home); };
        return std::any_of(exdates.begin(), exdates.end(), names) || std::any_of(moved.begin(), moved.end(), names);
    };

    std::vector<icaltimetype> occurrences;
    for (icalproperty *p = icalcomponent_get_first_property(group.master, ICAL_RDATE_PROPERTY); p;
         p = icalcomponent_get_next_property(group.master, ICAL_RDATE_PROPERTY)) {
        icaltimetype t = icalproperty_get_rdate(p).time;
        if (!icaltime_is_null_time(t)) {
            if (!t.zone && !icaltime_is_utc(t))
                t.zone = start.zone;
            occurrences.push_back(t);
        }
    }
    int added = 0;
    if (rule.freq != ICAL_NO_RECURRENCE) {
        occurrences.push_back(start);
        icalrecur_iterator *it = icalrecur_iterator_new(rule, start);
        if (!it) {
            problem(entry, firstDate, QStringLiteral("has an RRULE libical cannot expand"));
            return;
        }
        // Skip ahead to the window where the rule allows it (not with COUNT: it counts from DTSTART).
        if (rule.count == 0 && dateOf(start) < m_window.from) {
            icaltimetype from = onDate(start, Date::fromDaysSinceEpoch(m_window.from.daysSinceEpoch() - 1));
            icalrecur_iterator_set_start(it, from);
        }
        constexpr int kMaxSteps = 100000; // a rule that never reaches the window's end (guard)
        for (int step = 0; step < kMaxSteps; ++step) {
            icaltimetype t = icalrecur_iterator_next(it);
            if (icaltime_is_null_time(t))
                break;
            t.zone = start.zone;
            if (dateOf(t).daysSinceEpoch() > m_window.last().daysSinceEpoch() + 1) // zones differ by < 1 day
                break;
            occurrences.push_back(t);
        }
        icalrecur_iterator_free(it);
    }
    std::sort(occurrences.begin(), occurrences.end(),
              [&](const icaltimetype &a, const icaltimetype &b) { return icaltime_compare(a, b) < 0; });
    occurrences.erase(std::unique(occurrences.begin(), occurrences.end(),
                                  [](const icaltimetype &a, const icaltimetype &b) { return icaltime_compare(a, b) == 0; }),
                      occurrences.end());
    for (const icaltimetype &t : occurrences)
        if (!excluded(t) && addOccurrence(entry, t, duration, allDayDays))
            ++added;
    if (added == 0)
        ++m_result.outsideWindow;
}

/// SPEC §4's `days`: a daily or weekly rule (interval 1, BYDAY at most) without end, without
/// exceptions from the window on, begun by then, whose time in the home does not move with DST.
bool ICalendarReader::asWeekdays(const EventGroup &group, CalendarEntry entry, const icaltimetype &start,
                                 time_t duration, const icalrecurrencetype &rule)
{
    if ((rule.freq != ICAL_DAILY_RECURRENCE && rule.freq != ICAL_WEEKLY_RECURRENCE) || rule.interval != 1
        || rule.count != 0 || !icaltime_is_null_time(rule.until) || m_window.from < dateOf(start))
        return false;
    const short *lists[] = {rule.by_second, rule.by_minute, rule.by_hour, rule.by_month_day, rule.by_year_day,
                            rule.by_week_no, rule.by_month, rule.by_set_pos};
    for (const short *list : lists)
        if (list[0] != ICAL_RECURRENCE_ARRAY_MAX)
            return false;
    if (icalcomponent_get_first_property(group.master, ICAL_RDATE_PROPERTY))
        return false;
    for (icalproperty *p = icalcomponent_get_first_property(group.master, ICAL_EXDATE_PROPERTY); p;
         p = icalcomponent_get_next_property(group.master, ICAL_EXDATE_PROPERTY))
        if (!(dateOf(icalproperty_get_exdate(p)) < m_window.from))
            return false;
    for (icalcomponent *o : group.overrides)
        if (!(dateOf(icalcomponent_get_recurrenceid(o)) < m_window.from))
            return false;

    std::vector<Weekday> days;
    for (int i = 0; i < ICAL_BY_DAY_SIZE && rule.by_day[i] != ICAL_RECURRENCE_ARRAY_MAX; ++i) {
        if (icalrecurrencetype_day_position(rule.by_day[i]) != 0)
            return false;
        days.push_back(fromIcalWeekday(icalrecurrencetype_day_day_of_week(rule.by_day[i])));
    }
    if (days.empty() && rule.freq == ICAL_WEEKLY_RECURRENCE)
        days.push_back(dateOf(start).weekday());

    // The wall-clock time in the home must be the same all year round (zones with other DST dates).
    constexpr int kWeeks = 53;
    long shift = 0;
    for (int week = 0; week < kWeeks; ++week) {
        const Date d = Date::fromDaysSinceEpoch(m_window.from.daysSinceEpoch() + 7 * week);
        const time_t begin = instantOf(onDate(start, d), m_home);
        const LocalTime s = localOf(begin, m_home);
        const LocalTime e = localOf(begin + duration, m_home);
        const long dayShift = s.date.daysSinceEpoch() - d.daysSinceEpoch();
        const Seconds end = e.date == s.date ? e.seconds
                            : (e.seconds == 0 && e.date.daysSinceEpoch() == s.date.daysSinceEpoch() + 1) ? kDaySeconds
                                                                                                         : -1;
        if (end < 0)
            return false; // runs past midnight: the expansion reports it
        if (week == 0) {
            entry.start = s.seconds;
            entry.end = end;
            shift = dayShift;
        } else if (s.seconds != entry.start || end != entry.end || dayShift != shift) {
            return false;
        }
    }
    if (shift != 0)
        for (Weekday &day : days)
            day = static_cast<Weekday>(((static_cast<int>(day) + shift) % 7 + 7) % 7);
    std::sort(days.begin(), days.end());
    if (days.size() == 7)
        days.clear();
    entry.days = days;
    m_result.entries.push_back(std::move(entry));
    return true;
}

} // namespace

bool looksLikeICalendar(const QByteArray &bytes)
{
    QByteArray head = bytes.left(4096);
    if (head.startsWith("\xEF\xBB\xBF"))
        head = head.mid(3);
    return head.trimmed().left(15).toUpper() == "BEGIN:VCALENDAR";
}

bool isKnownTimeZone(const QString &ianaName)
{
    return !ianaName.isEmpty() && zoneNamed(ianaName) != nullptr;
}

ReadResult readICalendar(const QByteArray &bytes, const QString &fileName, const QString &timeZone,
                         const ImportWindow &window)
{
    icaltimezone *home = zoneNamed(timeZone);
    if (!home) {
        ReadResult result;
        result.problems.push_back({Problem::Severity::Error, fileName, {}, {}, {},
                                   QStringLiteral("the home's time zone “%1” is not a known IANA time zone").arg(timeZone)});
        return result;
    }
    return ICalendarReader(fileName, home, window).read(bytes);
}

} // namespace musb::calendar
