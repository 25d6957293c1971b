#include "hometables.h"

#include "hometablesupport.h"

#include "connection.h"
#include "storeerror.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QSqlError>
#include <QSqlQuery>

#include <array>
#include <iterator>

namespace musb::store {

using namespace tables;

namespace {

QString daysText(const std::vector<Weekday> &days)
{
    QStringList names;
    for (Weekday d : days)
        names << QString::fromLatin1(weekdayName(d).data(), qsizetype(weekdayName(d).size()));
    return nonNull(names.join(u','));
}

// ---- unknown members -------------------------------------------------------------------------

/// The extra* hashes of HomeDocument, by the name they have in homes.extra_other.
struct ExtraHash final
{
    const char *name;
    QHash<QString, QJsonObject> HomeDocument::*member;
};

constexpr ExtraHash kExtraHashes[] = {
    {"feature", &HomeDocument::extraFeature},   {"feature_properties", &HomeDocument::extraFeatureProperties},
    {"geometry", &HomeDocument::extraGeometry}, {"quiet", &HomeDocument::extraQuiet},
    {"class", &HomeDocument::extraClass},       {"resident", &HomeDocument::extraResident},
    {"schedule_item", &HomeDocument::extraScheduleItem}, {"absence", &HomeDocument::extraAbsence},
    {"level", &HomeDocument::extraLevel},       {"stop", &HomeDocument::extraStop},
    {"out_of_service", &HomeDocument::extraOutOfService},
};

/// The keys that have a row to live in, per extra hash (in kExtraHashes order).
std::array<QSet<QString>, std::size(kExtraHashes)> ownedKeys(const HomeDocument &d)
{
    QSet<QString> features, quiet, classes, residents, items, absences, levels, stops, outOfService;
    for (const Region &r : d.home.regions) {
        features << sqlText(r.id);
        for (size_t i = 0; i < r.robotQuiet.size(); ++i)
            quiet << HomeDocument::itemKey(r.id, qsizetype(i));
    }
    for (const Doorway &w : d.home.doorways)
        features << sqlText(w.id);
    for (const Connector &c : d.home.connectors) {
        features << sqlText(c.id);
        for (size_t i = 0; i < c.stops.size(); ++i)
            stops << HomeDocument::itemKey(c.id, qsizetype(i));
        for (size_t i = 0; i < c.outOfService.size(); ++i)
            outOfService << HomeDocument::itemKey(c.id, qsizetype(i));
    }
    for (const Level &l : d.home.levels)
        levels << sqlText(l.id);
    for (const RoomClass &c : d.home.classes)
        classes << sqlText(c.id);
    for (const Resident &r : d.home.residents) {
        residents << sqlText(r.id);
        for (size_t i = 0; i < r.schedule.size(); ++i)
            items << HomeDocument::itemKey(r.id, qsizetype(i));
        for (size_t i = 0; i < r.absent.size(); ++i)
            absences << HomeDocument::itemKey(r.id, qsizetype(i));
    }
    return {features, features, features, quiet, classes, residents, items, absences, levels, stops, outOfService};
}

/// Unknown members whose owner is not in the home: kept all the same (lossless, whatever the keys).
QJsonObject otherExtras(const HomeDocument &d)
{
    const auto owned = ownedKeys(d);
    QJsonObject other;
    for (size_t h = 0; h < std::size(kExtraHashes); ++h) {
        QJsonObject orphans;
        const QHash<QString, QJsonObject> &hash = d.*kExtraHashes[h].member;
        for (auto it = hash.constBegin(); it != hash.constEnd(); ++it)
            if (!owned[h].contains(it.key()))
                orphans.insert(it.key(), *it);
        if (!orphans.isEmpty())
            other.insert(QLatin1String(kExtraHashes[h].name), orphans);
    }
    return other;
}

void mergeOtherExtras(const QJsonObject &other, HomeDocument &d)
{
    for (const ExtraHash &extra : kExtraHashes) {
        const QJsonObject orphans = other.value(QLatin1String(extra.name)).toObject();
        for (auto it = orphans.constBegin(); it != orphans.constEnd(); ++it)
            (d.*extra.member).insert(it.key(), it.value().toObject());
    }
}

// ---- the homes row ---------------------------------------------------------------------------

const QStringList kHomeColumns{
    QStringLiteral("name"),        QStringLiteral("own_room_weight"), QStringLiteral("robot_start_region"),
    QStringLiteral("robot_speed"), QStringLiteral("sensing_range"),   QStringLiteral("dt"),
    QStringLiteral("analyzer_dt"), QStringLiteral("learned_slot"),    QStringLiteral("p_a"),
    QStringLiteral("a"),           QStringLiteral("b"),               QStringLiteral("gamma"),
    QStringLiteral("alpha"),       QStringLiteral("cooldown"),        QStringLiteral("search_seconds_per_m2"),
    QStringLiteral("h_drives"),    QStringLiteral("search_detect_prob"), QStringLiteral("dwell_minutes"),
    QStringLiteral("learned_min_days"), QStringLiteral("map_path"),    QStringLiteral("extra_top"),
    QStringLiteral("extra_musb"),  QStringLiteral("extra_robot"),     QStringLiteral("extra_parameters"),
    QStringLiteral("extra_other"),
};

/// The values of kHomeColumns, in order.
QVariantList homeValues(const HomeDocument &d)
{
    const Home &h = d.home;
    const Parameters &p = h.params;
    return {sqlText(h.name), h.ownRoomWeight, sqlText(h.robotStartRegion), p.robotSpeed, p.sensingRange, p.dt,
            p.analyzerDt, p.learnedSlot, p.pA, p.a, p.b, p.gamma, p.alpha, p.cooldown, p.searchSecondsPerM2,
            int(p.hDrives), p.searchDetectProb, p.dwellMinutes, p.learnedMinDays, nonNull(d.mapPath), objectColumn(d.extraTop), objectColumn(d.extraMusb),
            objectColumn(d.extraRobot), objectColumn(d.extraParameters), objectColumn(otherExtras(d))};
}

void readHomeRow(const QSqlQuery &q, HomeDocument &d)
{
    Home &h = d.home;
    Parameters &p = h.params;
    int c = 0;
    h.name = ss(q.value(c++));
    const QString name = sqlText(h.name);
    h.ownRoomWeight = q.value(c++).toDouble();
    h.robotStartRegion = ss(q.value(c++));
    for (double *field : {&p.robotSpeed, &p.sensingRange, &p.dt, &p.analyzerDt, &p.learnedSlot, &p.pA, &p.a,
                          &p.b, &p.gamma, &p.alpha})
        *field = q.value(c++).toDouble();
    p.cooldown = q.value(c++).toInt();
    p.searchSecondsPerM2 = q.value(c++).toDouble();
    p.hDrives = q.value(c++).toInt() != 0;
    p.searchDetectProb = q.value(c++).toDouble();
    p.dwellMinutes = q.value(c++).toDouble();
    p.learnedMinDays = q.value(c++).toInt();
    d.mapPath = q.value(c++).toString();
    d.extraTop = objectFrom(q.value(c++), name, QStringLiteral("extra_top"));
    d.extraMusb = objectFrom(q.value(c++), name, QStringLiteral("extra_musb"));
    d.extraRobot = objectFrom(q.value(c++), name, QStringLiteral("extra_robot"));
    d.extraParameters = objectFrom(q.value(c++), name, QStringLiteral("extra_parameters"));
    mergeOtherExtras(objectFrom(q.value(c++), name, QStringLiteral("extra_other")), d);
}

/// Counts rows written and reports them.
class RowCounter final
{
public:
    RowCounter(const HomeDocument &d, const HomeTables::Progress &progress)
        : m_progress(progress)
    {
        const Home &h = d.home;
        m_total = qsizetype(h.classes.size() + h.regions.size() + h.doorways.size() + h.residents.size()
                            + h.levels.size() + h.connectors.size());
        for (const Resident &r : h.residents)
            m_total += qsizetype(r.schedule.size() + r.absent.size());
    }
    void operator()()
    {
        ++m_done;
        if (m_progress)
            m_progress(m_done, m_total);
    }

private:
    const HomeTables::Progress &m_progress;
    qsizetype m_done = 0;
    qsizetype m_total = 0;
};

} // namespace

qint64 HomeTables::insertHome(const HomeDocument &document, const QString &identity, qint64 nowMs) const
{
    QStringList marks;
    for (qsizetype i = 0; i < kHomeColumns.size() + 4; ++i)
        marks << QStringLiteral("?");
    QVariantList values = homeValues(document);
    values << nowMs << nonNull(identity) << nowMs << qint64(1);
    QSqlQuery query = m_connection.exec(
        QStringLiteral("INSERT INTO homes (%1, created_at, updated_by, updated_at, row_version) VALUES (%2) RETURNING id")
            .arg(kHomeColumns.join(u", "), marks.join(u", ")),
        values);
    if (!query.next())
        m_connection.fail(query.lastError(), QStringLiteral("INSERT INTO homes"));
    return query.value(0).toLongLong();
}

bool HomeTables::updateHome(qint64 id, const HomeDocument &document, const QString &identity, qint64 nowMs,
                            std::optional<qint64> expectedVersion) const
{
    QString sets;
    for (const QString &column : kHomeColumns)
        sets += column + QStringLiteral(" = ?, ");
    QVariantList values = homeValues(document);
    values << nonNull(identity) << nowMs << id;
    QString sql = QStringLiteral("UPDATE homes SET %1updated_by = ?, updated_at = ?, row_version = row_version + 1 "
                                 "WHERE id = ?")
                      .arg(sets);
    if (expectedVersion) {
        sql += QStringLiteral(" AND row_version = ?");
        values << *expectedVersion;
    }
    return m_connection.exec(sql, values).numRowsAffected() == 1;
}

void HomeTables::writeContents(qint64 id, const HomeDocument &d, const Progress &progress) const
{
    const Connection &c = m_connection;
    // Residents first: their schedule items and absences go with them (ON DELETE CASCADE).
    // Connectors likewise, with their stops.
    for (const char *table : {"residents", "connectors", "doorways", "regions", "room_classes", "levels"})
        c.exec(QStringLiteral("DELETE FROM %1 WHERE home_id = ?").arg(QLatin1String(table)), {id});
    RowCounter row(d, progress);

    QSqlQuery cls = c.prepare(QStringLiteral("INSERT INTO room_classes (home_id, class_key, ord, name, "
                                             "spare_time_weight, is_private, color, extra) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.classes.size(); ++i, row()) {
        const RoomClass &k = d.home.classes[i];
        run(c, cls, {id, sqlText(k.id), int(i), sqlText(k.name), k.spareTimeWeight, int(k.isPrivate), sqlText(k.color),
                     hashColumn(d.extraClass, sqlText(k.id))});
    }

    QSqlQuery region = c.prepare(QStringLiteral(
        "INSERT INTO regions (home_id, region_key, ord, name, class_key, polygon, robot_allowed, robot_quiet, "
        "extra, extra_properties, extra_geometry, extra_quiet, level_key) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.regions.size(); ++i, row()) {
        const Region &r = d.home.regions[i];
        const QString key = sqlText(r.id);
        run(c, region, {id, key, int(i), sqlText(r.name), sqlText(r.classId), polygonText(r.polygon), int(r.robotAllowed),
                        windowsText(r.robotQuiet), hashColumn(d.extraFeature, key),
                        hashColumn(d.extraFeatureProperties, key), hashColumn(d.extraGeometry, key),
                        indexedExtras(d.extraQuiet, r.id, r.robotQuiet.size()), sqlText(r.level)});
    }

    QSqlQuery door = c.prepare(QStringLiteral(
        "INSERT INTO doorways (home_id, doorway_key, ord, region_a, region_b, a_x, a_y, b_x, b_y, closed, extra, "
        "extra_properties, extra_geometry, level_key) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.doorways.size(); ++i, row()) {
        const Doorway &w = d.home.doorways[i];
        const QString key = sqlText(w.id);
        run(c, door, {id, key, int(i), sqlText(w.between[0]), sqlText(w.between[1]), w.a.x(), w.a.y(), w.b.x(), w.b.y(),
                      int(w.closed), hashColumn(d.extraFeature, key), hashColumn(d.extraFeatureProperties, key),
                      hashColumn(d.extraGeometry, key), sqlText(w.level)});
    }
    writeLevels(id, d, [&row] { row(); });

    QSqlQuery resident = c.prepare(QStringLiteral("INSERT INTO residents (home_id, resident_key, ord, name, room, "
                                                  "speed, extra, stairs) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    QSqlQuery item = c.prepare(QStringLiteral(
        "INSERT INTO schedule_items (home_id, resident_key, ord, start_time, end_time, region, available, title, "
        "days, on_date, extra) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    QSqlQuery absence = c.prepare(QStringLiteral("INSERT INTO absences (home_id, resident_key, ord, from_date, "
                                                 "to_date, reason, extra) VALUES (?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.residents.size(); ++i, row()) {
        const Resident &r = d.home.residents[i];
        const QString key = sqlText(r.id);
        run(c, resident, {id, key, int(i), sqlText(r.name), sqlText(r.room), r.speed, hashColumn(d.extraResident, key),
                          int(r.stairs)});
        for (size_t j = 0; j < r.schedule.size(); ++j, row()) {
            const ScheduleItem &s = r.schedule[j];
            run(c, item, {id, key, int(j), s.start, s.end, sqlText(s.region), int(s.available), sqlText(s.title),
                          daysText(s.days), sqlText(s.date ? s.date->toString() : std::string()),
                          hashColumn(d.extraScheduleItem, HomeDocument::itemKey(r.id, qsizetype(j)))});
        }
        for (size_t j = 0; j < r.absent.size(); ++j, row()) {
            const Absence &a = r.absent[j];
            run(c, absence, {id, key, int(j), sqlText(a.from.toString()), sqlText(a.to.toString()), sqlText(a.reason),
                             hashColumn(d.extraAbsence, HomeDocument::itemKey(r.id, qsizetype(j)))});
        }
    }
}

namespace {

QByteArray sha256Hex(const QByteArray &bytes)
{
    return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
}

} // namespace

bool HomeTables::MapDigest::isOf(const MapUnderlay &map) const
{
    return !imageSha256.isEmpty() && yaml == map.yaml && imageName == map.imageName && imageSha256 == sha256Hex(map.image);
}

void HomeTables::writeMap(qint64 id, const std::optional<MapUnderlay> &map) const
{
    m_connection.exec(QStringLiteral("DELETE FROM map_underlays WHERE home_id = ?"), {id});
    if (map)
        m_connection.exec(QStringLiteral("INSERT INTO map_underlays (home_id, yaml, image_name, image, image_sha256) "
                                         "VALUES (?, ?, ?, ?, ?)"),
                          {id, map->yaml.isNull() ? QByteArray("") : map->yaml, nonNull(map->imageName), map->image,
                           QString::fromLatin1(sha256Hex(map->image))});
}

std::optional<HomeTables::MapDigest> HomeTables::mapDigest(qint64 id) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT yaml, image_name, image_sha256 FROM map_underlays WHERE home_id = ?"), {id});
    if (!q.next())
        return std::nullopt;
    return MapDigest{q.value(0).toByteArray(), q.value(1).toString(), q.value(2).toString().toLatin1()};
}

std::optional<MapUnderlay> HomeTables::readMap(qint64 id) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT yaml, image_name, image FROM map_underlays WHERE home_id = ?"), {id});
    if (!q.next())
        return std::nullopt;
    return MapUnderlay{q.value(0).toByteArray(), q.value(1).toString(), q.value(2).toByteArray()};
}

void HomeTables::writeLevelMaps(qint64 id, const QHash<QString, MapUnderlay> &maps) const
{
    m_connection.exec(QStringLiteral("DELETE FROM level_map_underlays WHERE home_id = ?"), {id});
    for (auto m = maps.cbegin(); m != maps.cend(); ++m)
        insertLevelMap(id, m.key(), *m);
}

void HomeTables::writeLevelMap(qint64 id, const QString &level, const MapUnderlay &map) const
{
    removeLevelMaps(id, {level});
    insertLevelMap(id, level, map);
}

void HomeTables::insertLevelMap(qint64 id, const QString &level, const MapUnderlay &map) const
{
    m_connection.exec(QStringLiteral("INSERT INTO level_map_underlays (home_id, level_key, yaml, image_name, image, image_sha256) "
                                     "VALUES (?, ?, ?, ?, ?, ?)"),
                      {id, level, map.yaml.isNull() ? QByteArray("") : map.yaml, nonNull(map.imageName), map.image,
                       QString::fromLatin1(sha256Hex(map.image))});
}

void HomeTables::removeLevelMaps(qint64 id, const QStringList &levels) const
{
    for (const QString &level : levels)
        m_connection.exec(QStringLiteral("DELETE FROM level_map_underlays WHERE home_id = ? AND level_key = ?"), {id, level});
}

QHash<QString, HomeTables::MapDigest> HomeTables::levelMapDigests(qint64 id) const
{
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT level_key, yaml, image_name, image_sha256 FROM level_map_underlays WHERE home_id = ?"), {id});
    QHash<QString, MapDigest> digests;
    while (q.next())
        digests.insert(q.value(0).toString(),
                       MapDigest{q.value(1).toByteArray(), q.value(2).toString(), q.value(3).toString().toLatin1()});
    return digests;
}

QHash<QString, MapUnderlay> HomeTables::readLevelMaps(qint64 id) const
{
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT level_key, yaml, image_name, image FROM level_map_underlays WHERE home_id = ?"), {id});
    QHash<QString, MapUnderlay> maps;
    while (q.next())
        maps.insert(q.value(0).toString(),
                    MapUnderlay{q.value(1).toByteArray(), q.value(2).toString(), q.value(3).toByteArray()});
    return maps;
}

HomeDocument HomeTables::read(qint64 id) const
{
    HomeDocument d;
    {
        QSqlQuery q = m_connection.exec(QStringLiteral("SELECT %1 FROM homes WHERE id = ?").arg(kHomeColumns.join(u", ")), {id});
        if (!q.next())
            throw StoreError(StoreError::Kind::NotFound, QStringLiteral("home %1 is gone").arg(id));
        readHomeRow(q, d);
    }
    readLevels(id, d);
    readClasses(id, d);
    readRegions(id, d);
    readDoorways(id, d);
    readConnectors(id, d);
    readResidents(id, d);
    readScheduleItems(id, d);
    readAbsences(id, d);
    return d;
}

void HomeTables::readClasses(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT class_key, name, spare_time_weight, is_private, color, "
                                                   "extra FROM room_classes WHERE home_id = ? ORDER BY ord"), {id});
    const QString home = sqlText(d.home.name);
    while (q.next()) {
        RoomClass k{ss(q.value(0)), ss(q.value(1)), q.value(2).toDouble(), q.value(3).toInt() != 0, ss(q.value(4))};
        readExtra(d.extraClass, sqlText(k.id), q.value(5), home, QStringLiteral("class ") + sqlText(k.id));
        d.home.classes.push_back(std::move(k));
    }
}

void HomeTables::readRegions(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT region_key, name, class_key, polygon, robot_allowed, robot_quiet, extra, "
                       "extra_properties, extra_geometry, extra_quiet, level_key FROM regions WHERE home_id = ? ORDER BY ord"),
        {id});
    const QString home = sqlText(d.home.name);
    while (q.next()) {
        Region r;
        r.id = ss(q.value(0));
        const QString key = sqlText(r.id);
        const QString what = QStringLiteral("region ") + key;
        r.name = ss(q.value(1));
        r.classId = ss(q.value(2));
        for (const auto &[x, y] : pairsFrom(q.value(3), home, what + QStringLiteral("'s polygon")))
            r.polygon.outer().push_back(Point(x, y));
        r.robotAllowed = q.value(4).toInt() != 0;
        for (const auto &[start, end] : pairsFrom(q.value(5), home, what + QStringLiteral("'s robot_quiet")))
            r.robotQuiet.push_back({start, end});
        readFeatureExtras(q, 6, key, d, home, what);
        readIndexedExtras(d.extraQuiet, r.id, objectFrom(q.value(9), home, what));
        r.level = ss(q.value(10));
        d.home.regions.push_back(std::move(r));
    }
}

void HomeTables::readDoorways(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT doorway_key, region_a, region_b, a_x, a_y, b_x, b_y, closed, extra, "
                       "extra_properties, extra_geometry, level_key FROM doorways WHERE home_id = ? ORDER BY ord"),
        {id});
    const QString home = sqlText(d.home.name);
    while (q.next()) {
        Doorway w;
        w.id = ss(q.value(0));
        const QString key = sqlText(w.id);
        w.between[0] = ss(q.value(1));
        w.between[1] = ss(q.value(2));
        w.a = Point(q.value(3).toDouble(), q.value(4).toDouble());
        w.b = Point(q.value(5).toDouble(), q.value(6).toDouble());
        w.closed = q.value(7).toInt() != 0;
        const QString what = QStringLiteral("doorway ") + key;
        readFeatureExtras(q, 8, key, d, home, what);
        w.level = ss(q.value(11));
        d.home.doorways.push_back(std::move(w));
    }
}

void HomeTables::readResidents(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT resident_key, name, room, speed, extra, stairs FROM residents "
                                                   "WHERE home_id = ? ORDER BY ord"), {id});
    const QString home = sqlText(d.home.name);
    while (q.next()) {
        Resident r;
        r.id = ss(q.value(0));
        r.name = ss(q.value(1));
        r.room = ss(q.value(2));
        r.speed = q.value(3).toDouble();
        readExtra(d.extraResident, sqlText(r.id), q.value(4), home, QStringLiteral("resident ") + sqlText(r.id));
        r.stairs = q.value(5).toInt() != 0;
        d.home.residents.push_back(std::move(r));
    }
}

namespace {

/// Resident rows by key, for their schedule items and absences.
QHash<QString, Resident *> residentsByKey(HomeDocument &d)
{
    QHash<QString, Resident *> byKey;
    for (Resident &r : d.home.residents)
        byKey.insert(sqlText(r.id), &r);
    return byKey;
}

Date dateFrom(const QVariant &column, const QString &home, const QString &what)
{
    const std::optional<Date> date = Date::parse(column.toString().toStdString());
    if (!date)
        damaged(home, what + QStringLiteral(": \"") + column.toString() + QStringLiteral("\" is not a date"));
    return *date;
}

} // namespace

void HomeTables::readScheduleItems(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT resident_key, start_time, end_time, region, available, title, days, on_date, extra "
                       "FROM schedule_items WHERE home_id = ? ORDER BY resident_key, ord"),
        {id});
    const QString home = sqlText(d.home.name);
    const QHash<QString, Resident *> residents = residentsByKey(d);
    while (q.next()) {
        Resident *r = residents.value(q.value(0).toString());
        const QString what = QStringLiteral("a schedule item of ") + q.value(0).toString();
        if (!r)
            damaged(home, what + QStringLiteral(": no such resident"));
        ScheduleItem s;
        s.start = q.value(1).toDouble();
        s.end = q.value(2).toDouble();
        s.region = ss(q.value(3));
        s.available = q.value(4).toInt() != 0;
        s.title = ss(q.value(5));
        for (const QString &name : q.value(6).toString().split(u',', Qt::SkipEmptyParts)) {
            const std::optional<Weekday> day = parseWeekday(name.toStdString());
            if (!day)
                damaged(home, what + QStringLiteral(": \"") + name + QStringLiteral("\" is not a weekday"));
            s.days.push_back(*day);
        }
        if (!q.value(7).toString().isEmpty())
            s.date = dateFrom(q.value(7), home, what);
        readExtra(d.extraScheduleItem, HomeDocument::itemKey(r->id, qsizetype(r->schedule.size())), q.value(8), home,
                  what);
        r->schedule.push_back(std::move(s));
    }
}

void HomeTables::readAbsences(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT resident_key, from_date, to_date, reason, extra FROM absences "
                                                   "WHERE home_id = ? ORDER BY resident_key, ord"), {id});
    const QString home = sqlText(d.home.name);
    const QHash<QString, Resident *> residents = residentsByKey(d);
    while (q.next()) {
        Resident *r = residents.value(q.value(0).toString());
        const QString what = QStringLiteral("an absence of ") + q.value(0).toString();
        if (!r)
            damaged(home, what + QStringLiteral(": no such resident"));
        Absence a{dateFrom(q.value(1), home, what), dateFrom(q.value(2), home, what), ss(q.value(3))};
        readExtra(d.extraAbsence, HomeDocument::itemKey(r->id, qsizetype(r->absent.size())), q.value(4), home, what);
        r->absent.push_back(std::move(a));
    }
}

} // namespace musb::store
