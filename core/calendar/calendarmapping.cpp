#include "calendarmapping.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTimeZone>

namespace musb::calendar {

namespace {

const QLatin1String kMappingMember("calendar");
const QLatin1String kTimeZoneMember("time_zone");

QStringList idsOf(const QJsonValue &value, const QString &key, QStringList *errors)
{
    if (value.isString())
        return {value.toString()};
    QStringList ids;
    if (value.isArray())
        for (const QJsonValue &v : value.toArray())
            if (v.isString())
                ids << v.toString();
    if (ids.isEmpty() && errors)
        *errors << QStringLiteral("calendar.residents.%1 must be a resident id or a list of ids").arg(key);
    return ids;
}

} // namespace

CalendarMapping CalendarMapping::fromJson(const QJsonObject &object, QStringList *errors)
{
    CalendarMapping m;
    const QJsonObject residents = object.value(QLatin1String("residents")).toObject();
    for (auto it = residents.begin(); it != residents.end(); ++it)
        if (const QStringList ids = idsOf(it.value(), it.key(), errors); !ids.isEmpty())
            m.residents.insert(it.key(), ids);
    const QJsonObject regions = object.value(QLatin1String("regions")).toObject();
    for (auto it = regions.begin(); it != regions.end(); ++it) {
        if (it.value().isString())
            m.regions.insert(it.key(), it.value().toString());
        else if (errors)
            *errors << QStringLiteral("calendar.regions.%1 must be a region id").arg(it.key());
    }
    const QJsonObject available = object.value(QLatin1String("available")).toObject();
    for (auto it = available.begin(); it != available.end(); ++it) {
        if (it.value().isBool())
            m.available.insert(it.key(), it.value().toBool());
        else if (errors)
            *errors << QStringLiteral("calendar.available.%1 must be true or false").arg(it.key());
    }
    for (const QJsonValue &v : object.value(QLatin1String("everyone")).toArray())
        if (v.isString())
            m.everyone << v.toString();
    const QJsonObject defaults = object.value(QLatin1String("default_available")).toObject();
    m.groupAvailable = defaults.value(QLatin1String("group")).toBool(true);
    m.individualAvailable = defaults.value(QLatin1String("individual")).toBool(false);
    for (const QString &key : object.keys())
        if (!QStringList{"residents", "regions", "available", "everyone", "default_available"}.contains(key) && errors)
            *errors << QStringLiteral("calendar.%1 is not a member of the mapping").arg(key);
    return m;
}

QJsonObject CalendarMapping::toJson() const
{
    QJsonObject o;
    QJsonObject res;
    for (auto it = residents.begin(); it != residents.end(); ++it)
        res.insert(it.key(), it.value().size() == 1 ? QJsonValue(it.value().first())
                                                    : QJsonValue(QJsonArray::fromStringList(it.value())));
    if (!res.isEmpty())
        o.insert(QLatin1String("residents"), res);
    QJsonObject reg;
    for (auto it = regions.begin(); it != regions.end(); ++it)
        reg.insert(it.key(), it.value());
    if (!reg.isEmpty())
        o.insert(QLatin1String("regions"), reg);
    QJsonObject avail;
    for (auto it = available.begin(); it != available.end(); ++it)
        avail.insert(it.key(), it.value());
    if (!avail.isEmpty())
        o.insert(QLatin1String("available"), avail);
    if (!everyone.isEmpty())
        o.insert(QLatin1String("everyone"), QJsonArray::fromStringList(everyone));
    if (!groupAvailable || individualAvailable)
        o.insert(QLatin1String("default_available"),
                 QJsonObject{{QLatin1String("group"), groupAvailable}, {QLatin1String("individual"), individualAvailable}});
    return o;
}

CalendarMapping mappingOf(const doc::HomeDocument &home, QStringList *errors)
{
    const QJsonValue v = home.extraMusb.value(kMappingMember);
    if (!v.isUndefined() && !v.isObject() && errors)
        *errors << QStringLiteral("musb.calendar must be an object");
    return CalendarMapping::fromJson(v.toObject(), errors);
}

void setMapping(doc::HomeDocument &home, const CalendarMapping &mapping)
{
    const QJsonObject o = mapping.toJson();
    if (o.isEmpty())
        home.extraMusb.remove(kMappingMember);
    else
        home.extraMusb.insert(kMappingMember, o);
}

CalendarMapping readMappingFile(const QString &path, QStringList *errors)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *errors << QStringLiteral("%1: cannot read the mapping: %2").arg(path, file.errorString());
        return {};
    }
    QJsonParseError error{};
    const QJsonDocument json = QJsonDocument::fromJson(file.read(1 << 20), &error);
    if (!json.isObject()) {
        *errors << QStringLiteral("%1: the mapping is not a JSON object%2")
                       .arg(path, error.error ? QStringLiteral(" (%1)").arg(error.errorString()) : QString());
        return {};
    }
    QJsonObject o = json.object();
    if (o.value(kMappingMember).isObject())
        o = o.value(kMappingMember).toObject();
    QStringList faults;
    CalendarMapping m = CalendarMapping::fromJson(o, &faults);
    for (const QString &f : faults)
        *errors << path + QStringLiteral(": ") + f;
    return m;
}

QString timeZoneOf(const doc::HomeDocument &home)
{
    const QString name = home.extraParameters.value(kTimeZoneMember).toString();
    return name.isEmpty() ? QString::fromUtf8(QTimeZone::systemTimeZoneId()) : name;
}

bool hasTimeZone(const doc::HomeDocument &home)
{
    return !home.extraParameters.value(kTimeZoneMember).toString().isEmpty();
}

void setTimeZone(doc::HomeDocument &home, const QString &ianaName)
{
    if (ianaName.isEmpty())
        home.extraParameters.remove(kTimeZoneMember);
    else
        home.extraParameters.insert(kTimeZoneMember, ianaName);
}

} // namespace musb::calendar
