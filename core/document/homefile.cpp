#include "homefile.h"

#include "homefilereader.h"
#include "jsonwriter.h"

#include "model/validation.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QSaveFile>

#include <cmath>

namespace musb::doc {

namespace {

QString q(const std::string &s) { return QString::fromStdString(s); }

/// The order members are written in, wherever they occur; anything else follows alphabetically.
const QStringList &memberOrder()
{
    static const QStringList order{
        "type", "id", "format", "version", "kind", "name", "class", "level", "elevation", "between", "closed",
        "stops", "ride_seconds_per_level", "door_seconds", "mean_wait_seconds", "seconds",
        "robot_allowed", "out_of_service", "robot_quiet", "room", "speed", "stairs", "sensing_range", "start_region",
        "schedule", "absent", "start", "end", "region", "available", "title", "days", "date",
        "from", "to", "reason", "spare_time_weight", "private", "color", "room_classes",
        "own_room_weight", "robot", "parameters", "levels", "map", "properties", "geometry", "coordinates",
        "musb", "features", "residents",
        "dt", "analyzer_dt", "learned_slot", "p_a", "a", "b", "gamma", "alpha", "cooldown",
        "search_seconds_per_m2", "h_drives", "search_detect_prob", "dwell_minutes", "learned_min_days"};
    return order;
}

QJsonArray position(const Point &p) { return QJsonArray{fileCoordinate(p.x()), fileCoordinate(p.y())}; }

QString timeText(Seconds t)
{
    const long s = std::lround(t);
    const QString hm = QStringLiteral("%1:%2").arg(s / 3600, 2, 10, QLatin1Char('0')).arg((s / 60) % 60, 2, 10, QLatin1Char('0'));
    return s % 60 == 0 ? hm : hm + QStringLiteral(":%1").arg(s % 60, 2, 10, QLatin1Char('0'));
}

/// o with the unknown members of extra added back (known members win on a clash).
QJsonObject withExtra(QJsonObject o, const QJsonObject &extra)
{
    for (auto it = extra.begin(); it != extra.end(); ++it)
        if (!o.contains(it.key()))
            o.insert(it.key(), it.value());
    return o;
}

QJsonObject extraOf(const QHash<QString, QJsonObject> &hash, const QString &key)
{
    return hash.value(key);
}

/// A list of [start, end) windows, each with its unknown members (keys "owner#index" in extra).
QJsonArray windowsArray(const std::vector<TimeWindow> &windows, const QHash<QString, QJsonObject> &extra,
                        const std::string &owner)
{
    QJsonArray array;
    for (size_t i = 0; i < windows.size(); ++i)
        array.append(withExtra({{"start", timeText(windows[i].start)}, {"end", timeText(windows[i].end)}},
                               extraOf(extra, HomeDocument::itemKey(owner, qsizetype(i)))));
    return array;
}

QJsonArray levelsArray(const HomeDocument &doc)
{
    QJsonArray levels;
    for (const Level &l : doc.home.levels) {
        QJsonObject o{{"id", q(l.id)}, {"elevation", l.elevation}};
        if (!l.name.empty())
            o.insert("name", q(l.name));
        if (!l.map.empty())
            o.insert("map", q(l.map));
        levels.append(withExtra(o, extraOf(doc.extraLevel, q(l.id))));
    }
    return levels;
}

QJsonObject musbObject(const HomeDocument &doc)
{
    const Home &home = doc.home;
    QJsonArray classes;
    for (const RoomClass &c : home.classes) {
        QJsonObject o{{"id", q(c.id)}, {"name", q(c.name)}, {"spare_time_weight", c.spareTimeWeight}};
        if (c.isPrivate)
            o.insert("private", true);
        if (!c.color.empty())
            o.insert("color", q(c.color));
        classes.append(withExtra(o, extraOf(doc.extraClass, q(c.id))));
    }
    const Parameters &p = home.params;
    const QJsonObject robot{{"speed", p.robotSpeed}, {"sensing_range", p.sensingRange},
                            {"start_region", q(home.robotStartRegion)}};
    const QJsonObject params{{"dt", p.dt}, {"analyzer_dt", p.analyzerDt}, {"learned_slot", p.learnedSlot},
                             {"p_a", p.pA}, {"a", p.a}, {"b", p.b}, {"gamma", p.gamma}, {"alpha", p.alpha},
                             {"cooldown", p.cooldown}, {"search_seconds_per_m2", p.searchSecondsPerM2},
                             {"h_drives", p.hDrives}, {"search_detect_prob", p.searchDetectProb},
                             {"dwell_minutes", p.dwellMinutes}, {"learned_min_days", p.learnedMinDays}};
    QJsonObject musb{{"format", "musb-home"}, {"version", 1}, {"name", q(home.name)},
                     {"room_classes", classes}, {"own_room_weight", home.ownRoomWeight},
                     {"robot", withExtra(robot, doc.extraRobot)},
                     {"parameters", withExtra(params, doc.extraParameters)}};
    if (!doc.mapPath.isEmpty())
        musb.insert("map", doc.mapPath);
    if (!home.levels.empty()) // a home of one implicit level writes none (SPEC §14)
        musb.insert("levels", levelsArray(doc));
    return withExtra(musb, doc.extraMusb);
}

QJsonObject feature(const HomeDocument &doc, const QString &id, const QJsonObject &props, const QJsonObject &geometry)
{
    return withExtra(QJsonObject{{"type", "Feature"},
                                 {"id", id},
                                 {"properties", withExtra(props, extraOf(doc.extraFeatureProperties, id))},
                                 {"geometry", withExtra(geometry, extraOf(doc.extraGeometry, id))}},
                     extraOf(doc.extraFeature, id));
}

QJsonObject regionFeature(const HomeDocument &doc, const Region &r)
{
    const QString id = q(r.id);
    QJsonObject props{{"kind", "region"}, {"class", q(r.classId)}};
    if (!r.name.empty())
        props.insert("name", q(r.name));
    if (!r.robotAllowed)
        props.insert("robot_allowed", false);
    if (!r.level.empty())
        props.insert("level", q(r.level));
    if (!r.robotQuiet.empty())
        props.insert("robot_quiet", windowsArray(r.robotQuiet, doc.extraQuiet, r.id));
    QJsonArray ring;
    for (const Point &p : r.polygon.outer())
        ring.append(position(p));
    // QJsonArray{ring} would be a copy of ring with clang (CWG 1467), not [ring]: build it explicitly.
    QJsonArray rings;
    rings.append(ring);
    return feature(doc, id, props, {{"type", "Polygon"}, {"coordinates", rings}});
}

QJsonObject doorwayFeature(const HomeDocument &doc, const Doorway &d)
{
    QJsonObject props{{"kind", "doorway"}, {"between", QJsonArray{q(d.between[0]), q(d.between[1])}}};
    if (d.closed)
        props.insert("closed", true);
    if (!d.level.empty())
        props.insert("level", q(d.level));
    return feature(doc, q(d.id), props, {{"type", "LineString"}, {"coordinates", QJsonArray{position(d.a), position(d.b)}}});
}

/// A lift (MultiPoint of its doors, in stop order) or a staircase (LineString of its two ends).
QJsonObject connectorFeature(const HomeDocument &doc, const Connector &c)
{
    QJsonArray stops, doors;
    for (size_t i = 0; i < c.stops.size(); ++i) {
        const ConnectorStop &stop = c.stops[i];
        QJsonObject o{{"region", q(stop.region)}};
        if (!stop.level.empty())
            o.insert("level", q(stop.level));
        stops.append(withExtra(o, extraOf(doc.extraStop, HomeDocument::itemKey(c.id, qsizetype(i)))));
        doors.append(position(stop.door));
    }
    QJsonObject props{{"kind", c.isLift() ? "lift" : "stairs"}, {"stops", stops}};
    if (!c.name.empty())
        props.insert("name", q(c.name));
    if (c.isLift()) {
        props.insert("ride_seconds_per_level", c.rideSecondsPerLevel);
        props.insert("door_seconds", c.doorSeconds);
        props.insert("mean_wait_seconds", c.meanWaitSeconds);
        props.insert("robot_allowed", c.robotAllowed);
        if (!c.outOfService.empty())
            props.insert("out_of_service", windowsArray(c.outOfService, doc.extraOutOfService, c.id));
    } else {
        props.insert("seconds", c.seconds);
    }
    const bool line = !c.isLift() && c.stops.size() == 2;
    return feature(doc, q(c.id), props, {{"type", line ? "LineString" : "MultiPoint"}, {"coordinates", doors}});
}

QJsonObject scheduleItem(const HomeDocument &doc, const Resident &p, size_t index)
{
    const ScheduleItem &item = p.schedule[index];
    QJsonObject o{{"start", timeText(item.start)}, {"end", timeText(item.end)}, {"region", q(item.region)},
                  {"available", item.available}};
    if (!item.title.empty())
        o.insert("title", q(item.title));
    if (!item.days.empty()) {
        QJsonArray days;
        for (Weekday d : item.days)
            days.append(QString::fromLatin1(weekdayName(d).data(), qsizetype(weekdayName(d).size())));
        o.insert("days", days);
    }
    if (item.date)
        o.insert("date", q(item.date->toString()));
    return withExtra(o, extraOf(doc.extraScheduleItem, HomeDocument::itemKey(p.id, qsizetype(index))));
}

QJsonObject resident(const HomeDocument &doc, const Resident &p)
{
    QJsonArray schedule;
    for (size_t i = 0; i < p.schedule.size(); ++i)
        schedule.append(scheduleItem(doc, p, i));
    QJsonObject o{{"id", q(p.id)}, {"name", q(p.name)}, {"room", q(p.room)}, {"speed", p.speed},
                  {"schedule", schedule}};
    if (!p.stairs)
        o.insert("stairs", false);
    if (!p.absent.empty()) {
        QJsonArray absent;
        for (size_t i = 0; i < p.absent.size(); ++i) {
            const Absence &a = p.absent[i];
            QJsonObject e{{"from", q(a.from.toString())}, {"to", q(a.to.toString())}};
            if (!a.reason.empty())
                e.insert("reason", q(a.reason));
            absent.append(withExtra(e, extraOf(doc.extraAbsence, HomeDocument::itemKey(p.id, qsizetype(i)))));
        }
        o.insert("absent", absent);
    }
    return withExtra(o, extraOf(doc.extraResident, q(p.id)));
}

} // namespace

LoadResult loadHomeFile(const QString &path)
{
    const QFileInfo info(path);
    if (info.isDir())
        return {std::nullopt, {Issue::error("", IssueText{QT_TRANSLATE_NOOP("Issue", "cannot read the home file: it is a folder")})}};
    if (info.exists() && info.size() > kMaxHomeFileBytes)
        return {std::nullopt, {Issue::error("", fileTooLarge(info.size()))}};
    const auto unreadable = [](const QFile &file) {
        //: %1 is the system's reason ("No such file or directory")
        IssueText why{QT_TRANSLATE_NOOP("Issue", "cannot read the home file: %1"),
                      {issuearg::words(file.errorString().toStdString())}};
        return LoadResult{std::nullopt, {Issue::error("", std::move(why))}};
    };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return unreadable(file);
    // Read at most one byte more than allowed: a file that grew since the check is still refused.
    const QByteArray bytes = file.read(kMaxHomeFileBytes + 1);
    if (file.error() != QFileDevice::NoError)
        return unreadable(file);
    return parseHome(bytes, path);
}

LoadResult parseHome(const QByteArray &json, const QString &)
{
    return HomeFileReader().read(json);
}

QByteArray serializeHome(const HomeDocument &doc)
{
    QJsonArray features;
    for (const Region &r : doc.home.regions)
        features.append(regionFeature(doc, r));
    for (const Doorway &d : doc.home.doorways)
        features.append(doorwayFeature(doc, d));
    for (const Connector &c : doc.home.connectors)
        features.append(connectorFeature(doc, c));
    QJsonArray residents;
    for (const Resident &p : doc.home.residents)
        residents.append(resident(doc, p));
    const QJsonObject top = withExtra(
        {{"type", "FeatureCollection"}, {"musb", musbObject(doc)}, {"features", features}, {"residents", residents}},
        doc.extraTop);
    return JsonWriter(memberOrder()).write(top);
}

bool saveHomeFile(const HomeDocument &doc, const QString &path, QString *error)
{
    const auto fail = [&](const QString &why) {
        if (error)
            *error = QStringLiteral("cannot save %1: %2").arg(path, why);
        return false;
    };
    if (QFileInfo(path).isDir())
        return fail(QStringLiteral("it is a folder"));
    const QByteArray bytes = serializeHome(doc);
    QSaveFile file(path); // writes a temporary file and renames it over the old one on commit
    if (!file.open(QIODevice::WriteOnly))
        return fail(file.errorString());
    if (file.write(bytes) != bytes.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return fail(why);
    }
    if (!file.commit())
        return fail(file.errorString());
    return true;
}

musb::Issues checkHome(const HomeDocument &doc)
{
    return musb::validate(doc.home);
}

HomeDocument documentFor(musb::Home home)
{
    HomeDocument doc;
    doc.home = std::move(home);
    return doc;
}

} // namespace musb::doc
