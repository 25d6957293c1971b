#include "icalendarwriter.h"

#include "calendarmapping.h"
#include "itemsource.h"

#include <libical/ical.h>

#include <cstdlib>

namespace musb::calendar {

namespace {

icaltimetype civil(const Date &d, Seconds seconds, bool isDate)
{
    icaltimetype t = icaltime_null_time();
    t.year = d.year;
    t.month = d.month;
    t.day = d.day;
    t.is_date = isDate ? 1 : 0;
    if (!isDate) {
        const int s = static_cast<int>(seconds + 0.5);
        t.hour = s / 3600;
        t.minute = s / 60 % 60;
        t.second = s % 60;
        if (t.hour == 24) { // 24:00 is the next day's midnight
            t.hour = 0;
            icaltime_adjust(&t, 1, 0, 0, 0);
        }
    }
    return t;
}

void addTime(icalcomponent *event, icalproperty *property, const QByteArray &tzid)
{
    if (!tzid.isEmpty())
        icalproperty_add_parameter(property, icalparameter_new_tzid(tzid.constData()));
    icalcomponent_add_property(event, property);
}

void addX(icalcomponent *event, const char *name, const QString &value)
{
    icalproperty *p = icalproperty_new_x(value.toUtf8().constData());
    icalproperty_set_x_name(p, name);
    icalcomponent_add_property(event, p);
}

const char *icalDay(Weekday d)
{
    static const char *names[] = {"MO", "TU", "WE", "TH", "FR", "SA", "SU"};
    return names[static_cast<int>(d)];
}

/// The first date the item applies on, on or before anchor (a rule's DTSTART).
Date firstDate(const ScheduleItem &item, const Date &anchor)
{
    if (item.date)
        return *item.date;
    Date d = anchor;
    while (!item.appliesOn(d))
        d = Date::fromDaysSinceEpoch(d.daysSinceEpoch() - 1);
    return d;
}

} // namespace

QByteArray writeICalendar(const doc::HomeDocument &home, const ExportOptions &options)
{
    const QString zoneName = timeZoneOf(home);
    const bool utc = zoneName == u"UTC" || zoneName == u"Etc/UTC";
    icaltimezone *zone = utc ? icaltimezone_get_utc_timezone()
                             : icaltimezone_get_builtin_timezone(zoneName.toUtf8().constData());
    if (!zone)
        return {};
    const QByteArray tzid = utc ? QByteArray() : zoneName.toUtf8();

    icalcomponent *cal = icalcomponent_vanew(ICAL_VCALENDAR_COMPONENT, icalproperty_new_version("2.0"),
                                             icalproperty_new_prodid("-//M-USB Studio//musb schedule export//EN"),
                                             nullptr);
    addX(cal, "X-WR-CALNAME", QString::fromStdString(home.home.name));
    addX(cal, "X-WR-TIMEZONE", zoneName);
    if (!utc) { // the zone's rules, under its IANA name as Google and Nextcloud write it
        icalcomponent *vtz = icalcomponent_new_clone(icaltimezone_get_component(zone));
        icalproperty *id = icalcomponent_get_first_property(vtz, ICAL_TZID_PROPERTY);
        icalproperty_set_tzid(id, tzid.constData());
        for (icalproperty *p = icalcomponent_get_first_property(vtz, ICAL_X_PROPERTY); p;
             p = icalcomponent_get_first_property(vtz, ICAL_X_PROPERTY)) {
            icalcomponent_remove_property(vtz, p);
            icalproperty_free(p);
        }
        icalcomponent_add_component(cal, vtz);
    }
    const icaltimetype stamp = civil(options.anchor, 0, false);
    icaltimetype stampUtc = stamp;
    stampUtc.zone = icaltimezone_get_utc_timezone();

    for (const Resident &p : home.home.residents) {
        if (!options.resident.isEmpty() && QString::fromStdString(p.id) != options.resident)
            continue;
        for (size_t i = 0; i < p.schedule.size(); ++i) {
            const ScheduleItem &item = p.schedule[i];
            const Region *region = home.home.findRegion(item.region);
            icalcomponent *e = icalcomponent_new_vevent();
            const ItemSource source = sourceOf(home.extraScheduleItem.value(doc::HomeDocument::itemKey(p.id, qsizetype(i))));
            icalcomponent_set_uid(e, (contentUid(p.id, item) + QStringLiteral("@musb")).toUtf8().constData());
            icalcomponent_add_property(e, icalproperty_new_dtstamp(stampUtc));
            icalcomponent_set_summary(e, item.title.c_str());
            icalcomponent_set_location(e, (region && !region->name.empty() ? region->name : item.region).c_str());
            const Date first = firstDate(item, options.anchor);
            addTime(e, icalproperty_new_dtstart(civil(first, item.start, false)), tzid);
            addTime(e, icalproperty_new_dtend(civil(first, item.end, false)), tzid);
            if (!item.date) {
                QByteArray text = item.days.empty() ? "FREQ=DAILY" : "FREQ=WEEKLY;BYDAY=";
                for (size_t d = 0; d < item.days.size(); ++d)
                    text += QByteArray(d ? "," : "") + icalDay(item.days[d]);
                icalcomponent_add_property(e, icalproperty_new_rrule(icalrecurrencetype_from_string(text.constData())));
            }
            icalcomponent_add_property(e, icalproperty_new_transp(item.available ? ICAL_TRANSP_TRANSPARENT
                                                                                 : ICAL_TRANSP_OPAQUE));
            icalcomponent_set_description(
                e, QStringLiteral("%1 (%2)%3")
                       .arg(QString::fromStdString(p.name),
                            item.available ? QStringLiteral("may be disturbed") : QStringLiteral("not to be disturbed"),
                            source.isEmpty() ? QString() : QStringLiteral("; from %1").arg(source.file))
                       .toUtf8()
                       .constData());
            addX(e, "X-MUSB-RESIDENT", QString::fromStdString(p.id));
            addX(e, "X-MUSB-REGION", QString::fromStdString(item.region));
            addX(e, "X-MUSB-AVAILABLE", item.available ? QStringLiteral("TRUE") : QStringLiteral("FALSE"));
            icalcomponent_add_component(cal, e);
        }
        for (const Absence &a : p.absent) {
            icalcomponent *e = icalcomponent_new_vevent();
            icalcomponent_set_uid(e, (contentUid(p.id, a) + QStringLiteral("@musb")).toUtf8().constData());
            icalcomponent_add_property(e, icalproperty_new_dtstamp(stampUtc));
            icalcomponent_set_summary(
                e, QStringLiteral("%1 away%2")
                       .arg(QString::fromStdString(p.name),
                            a.reason.empty() ? QString() : QStringLiteral(": ") + QString::fromStdString(a.reason))
                       .toUtf8()
                       .constData());
            icalcomponent_add_property(e, icalproperty_new_dtstart(civil(a.from, 0, true)));
            icalcomponent_add_property(e, icalproperty_new_dtend(civil(Date::fromDaysSinceEpoch(a.to.daysSinceEpoch() + 1), 0, true)));
            icalcomponent_add_property(e, icalproperty_new_transp(ICAL_TRANSP_TRANSPARENT));
            addX(e, "X-MUSB-RESIDENT", QString::fromStdString(p.id));
            if (!a.reason.empty()) // libical drops empty values; no X-MUSB-REASON reads back as ""
                addX(e, "X-MUSB-REASON", QString::fromStdString(a.reason));
            icalcomponent_add_component(cal, e);
        }
    }
    char *text = icalcomponent_as_ical_string_r(cal);
    QByteArray bytes(text);
    std::free(text);
    icalcomponent_free(cal);
    return bytes;
}

} // namespace musb::calendar
