// The home tables that SPEC §14 adds: levels, connectors and their stops (schema version 4).

#include "hometables.h"

#include "hometablesupport.h"

namespace musb::store {

using namespace tables;

void HomeTables::writeLevels(qint64 id, const HomeDocument &d, const std::function<void()> &row) const
{
    const Connection &c = m_connection;
    QSqlQuery level = c.prepare(QStringLiteral("INSERT INTO levels (home_id, level_key, ord, name, elevation, map_path, "
                                               "extra) VALUES (?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.levels.size(); ++i, row()) {
        const Level &l = d.home.levels[i];
        run(c, level, {id, sqlText(l.id), int(i), sqlText(l.name), l.elevation, sqlText(l.map),
                       hashColumn(d.extraLevel, sqlText(l.id))});
    }
    QSqlQuery connector = c.prepare(QStringLiteral(
        "INSERT INTO connectors (home_id, connector_key, ord, name, kind, ride_seconds_per_level, door_seconds, "
        "mean_wait_seconds, robot_allowed, out_of_service, seconds, extra, extra_properties, extra_geometry, "
        "extra_out_of_service) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    QSqlQuery stop = c.prepare(QStringLiteral("INSERT INTO connector_stops (home_id, connector_key, ord, level_key, "
                                              "region, door_x, door_y, extra) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    for (size_t i = 0; i < d.home.connectors.size(); ++i, row()) {
        const Connector &k = d.home.connectors[i];
        const QString key = sqlText(k.id);
        run(c, connector, {id, key, int(i), sqlText(k.name), k.isLift() ? QStringLiteral("lift") : QStringLiteral("stairs"),
                           k.rideSecondsPerLevel, k.doorSeconds, k.meanWaitSeconds, int(k.robotAllowed),
                           windowsText(k.outOfService), k.seconds, hashColumn(d.extraFeature, key),
                           hashColumn(d.extraFeatureProperties, key), hashColumn(d.extraGeometry, key),
                           indexedExtras(d.extraOutOfService, k.id, k.outOfService.size())});
        for (size_t j = 0; j < k.stops.size(); ++j) {
            const ConnectorStop &s = k.stops[j];
            run(c, stop, {id, key, int(j), sqlText(s.level), sqlText(s.region), s.door.x(), s.door.y(),
                          hashColumn(d.extraStop, HomeDocument::itemKey(k.id, qsizetype(j)))});
        }
    }
}

void HomeTables::readLevels(qint64 id, HomeDocument &d) const
{
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT level_key, name, elevation, map_path, extra FROM levels "
                                                   "WHERE home_id = ? ORDER BY ord"), {id});
    const QString home = sqlText(d.home.name);
    while (q.next()) {
        Level l{ss(q.value(0)), ss(q.value(1)), q.value(2).toDouble(), ss(q.value(3))};
        readExtra(d.extraLevel, sqlText(l.id), q.value(4), home, QStringLiteral("level ") + sqlText(l.id));
        d.home.levels.push_back(std::move(l));
    }
}

void HomeTables::readConnectors(qint64 id, HomeDocument &d) const
{
    const QString home = sqlText(d.home.name);
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT connector_key, name, kind, ride_seconds_per_level, door_seconds, mean_wait_seconds, "
                       "robot_allowed, out_of_service, seconds, extra, extra_properties, extra_geometry, "
                       "extra_out_of_service FROM connectors WHERE home_id = ? ORDER BY ord"),
        {id});
    QHash<QString, size_t> byKey;
    while (q.next()) {
        Connector k;
        k.id = ss(q.value(0));
        const QString key = sqlText(k.id);
        const QString what = QStringLiteral("connector ") + key;
        k.name = ss(q.value(1));
        const QString kind = q.value(2).toString();
        if (kind != QLatin1String("lift") && kind != QLatin1String("stairs"))
            damaged(home, what + QStringLiteral(": \"") + kind + QStringLiteral("\" is not a kind of connector"));
        k.kind = kind == QLatin1String("lift") ? Connector::Kind::Lift : Connector::Kind::Stairs;
        k.rideSecondsPerLevel = q.value(3).toDouble();
        k.doorSeconds = q.value(4).toDouble();
        k.meanWaitSeconds = q.value(5).toDouble();
        k.robotAllowed = q.value(6).toInt() != 0;
        for (const auto &[start, end] : pairsFrom(q.value(7), home, what + QStringLiteral("'s out_of_service")))
            k.outOfService.push_back({start, end});
        k.seconds = q.value(8).toDouble();
        readFeatureExtras(q, 9, key, d, home, what);
        readIndexedExtras(d.extraOutOfService, k.id, objectFrom(q.value(12), home, what));
        byKey.insert(key, d.home.connectors.size());
        d.home.connectors.push_back(std::move(k));
    }
    QSqlQuery stops = m_connection.exec(
        QStringLiteral("SELECT connector_key, level_key, region, door_x, door_y, extra FROM connector_stops "
                       "WHERE home_id = ? ORDER BY connector_key, ord"),
        {id});
    while (stops.next()) {
        const QString key = stops.value(0).toString();
        const QString what = QStringLiteral("a stop of ") + key;
        if (!byKey.contains(key))
            damaged(home, what + QStringLiteral(": no such connector"));
        Connector &k = d.home.connectors[byKey.value(key)];
        readExtra(d.extraStop, HomeDocument::itemKey(k.id, qsizetype(k.stops.size())), stops.value(5), home, what);
        k.stops.push_back({ss(stops.value(1)), ss(stops.value(2)),
                           Point(stops.value(3).toDouble(), stops.value(4).toDouble())});
    }
}

} // namespace musb::store
