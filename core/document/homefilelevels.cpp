// The parts of a home file that SPEC §14 adds: musb.levels, and lifts and stairs as features.

#include "homefilereader.h"

#include "jsonmembers.h"

#include <limits>

namespace musb::doc {

using musb::issuearg::count;
using musb::issuearg::text;

void HomeFileReader::readLevels(const QJsonValue &value)
{
    if (value.isUndefined())
        return;
    readIdentified(value, QStringLiteral("musb.levels"), QT_TRANSLATE_NOOP("Issue", "an array of levels"),
                   QT_TRANSLATE_NOOP("Issue", "level %1"),
                   [this](const QString &id, const QJsonObject &o, const Context &c) {
        Level level;
        level.id = id.toStdString();
        if (const auto name = string(c, o, "name"))
            level.name = name->toStdString();
        if (const auto elevation = number(c, o, "elevation"))
            level.elevation = *elevation;
        if (const auto map = string(c, o, "map"))
            level.map = map->toStdString();
        keep(m_doc.extraLevel, id, unknownMembers(o, {"id", "name", "elevation", "map"}));
        m_doc.home.levels.push_back(std::move(level));
    });
}

void HomeFileReader::readConnector(const QString &id, const QJsonObject &feature, const QJsonObject &props,
                                   Connector::Kind kind)
{
    const bool lift = kind == Connector::Kind::Lift;
    const char *noun = lift ? QT_TRANSLATE_NOOP("Issue", "lift %1") : QT_TRANSLATE_NOOP("Issue", "stairs %1");
    const Context c{id, text({noun, {quotedId(id)}})};
    Connector connector;
    connector.id = id.toStdString();
    connector.kind = kind;
    if (const auto name = string(c, props, "name"))
        connector.name = name->toStdString();
    if (const auto stops = array(c, props, "stops"))
        readStops(connector, c, *stops);
    else if (!props.contains(QLatin1String("stops")))
        missing(c, "stops");
    if (lift) {
        const std::pair<const char *, Real *> numbers[] = {{"ride_seconds_per_level", &connector.rideSecondsPerLevel},
                                                           {"door_seconds", &connector.doorSeconds},
                                                           {"mean_wait_seconds", &connector.meanWaitSeconds}};
        for (const auto &[key, target] : numbers)
            if (const auto v = number(c, props, key))
                *target = *v;
        if (const auto allowed = boolean(c, props, "robot_allowed"))
            connector.robotAllowed = *allowed;
        readWindows(noun, "out_of_service", connector.id, props.value(QLatin1String("out_of_service")),
                    m_doc.extraOutOfService, connector.outOfService);
    } else if (const auto seconds = number(c, props, "seconds")) {
        connector.seconds = *seconds;
    }
    if (const auto geometry = object(c, feature, "geometry")) {
        if (const auto doors = readDoors(c, *geometry, kind)) {
            if (doors->size() == connector.stops.size()) {
                for (size_t i = 0; i < doors->size(); ++i)
                    connector.stops[i].door = (*doors)[i];
            } else {
                fault(c, {QT_TRANSLATE_NOOP("Issue", "the geometry has %1 positions for %2 stops; it needs one door per "
                                                     "stop, in the order of \"stops\""),
                          {count(doors->size()), count(connector.stops.size())}});
            }
        }
        keep(m_doc.extraGeometry, id, unknownMembers(*geometry, {"type", "coordinates"}));
    } else if (!feature.contains(QLatin1String("geometry"))) {
        missing(c, "geometry");
    }
    keep(m_doc.extraFeature, id, unknownMembers(feature, {"type", "id", "properties", "geometry"}));
    keep(m_doc.extraFeatureProperties, id,
         lift ? unknownMembers(props, {"kind", "name", "stops", "ride_seconds_per_level", "door_seconds",
                                       "mean_wait_seconds", "robot_allowed", "out_of_service"})
              : unknownMembers(props, {"kind", "name", "stops", "seconds"}));
    m_doc.home.connectors.push_back(std::move(connector));
}

void HomeFileReader::readStops(Connector &connector, const Context &c, const QJsonArray &stops)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (qsizetype i = 0; i < stops.size(); ++i) {
        // Every entry takes its place, faulty or not, so that the doors of the geometry stay in step.
        ConnectorStop stop{{}, {}, Point(nan, nan)};
        //: %1 is a lift or stairs, %2 the stop's number
        const Context s{c.feature, text({QT_TRANSLATE_NOOP("Issue", "%1, stop %2"), {c.object, count(size_t(i + 1))}})};
        if (!stops[i].isObject()) {
            fault(s, {QT_TRANSLATE_NOOP("Issue", "must be an object {\"level\", \"region\"}, not %1"), {jsonTypeArg(stops[i])}});
        } else {
            const QJsonObject o = stops[i].toObject();
            if (const auto level = string(s, o, "level"))
                stop.level = level->toStdString();
            if (const auto region = string(s, o, "region")) // a missing region is validate()'s to report
                stop.region = region->toStdString();
            keep(m_doc.extraStop, HomeDocument::itemKey(connector.id, i), unknownMembers(o, {"level", "region"}));
        }
        connector.stops.push_back(std::move(stop));
    }
}

std::optional<std::vector<Point>> HomeFileReader::readDoors(const Context &c, const QJsonObject &geometry,
                                                            Connector::Kind kind)
{
    const bool lift = kind == Connector::Kind::Lift;
    const QString type = geometry.value(QLatin1String("type")).toString();
    if (type != QLatin1String("MultiPoint") && (lift || type != QLatin1String("LineString"))) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the geometry must be %1, not %2"),
                  {text({lift ? QT_TRANSLATE_NOOP("Issue", "a MultiPoint of the stops' doors")
                              : QT_TRANSLATE_NOOP("Issue", "a LineString or MultiPoint of the two ends")}),
                   type.isEmpty() ? jsonTypeArg(geometry.value(QLatin1String("type"))) : words(quote(type))}});
        return std::nullopt;
    }
    const QJsonValue coordinates = geometry.value(QLatin1String("coordinates"));
    if (!coordinates.isArray()) {
        //: %1 is the geometry's GeoJSON type: MultiPoint or LineString
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the %1's \"coordinates\" must be an array of [x, y], not %2"),
                  {words(type), jsonTypeArg(coordinates)}});
        return std::nullopt;
    }
    std::vector<Point> doors;
    bool complete = true;
    const QJsonArray positions = coordinates.toArray();
    for (qsizetype i = 0; i < positions.size(); ++i) {
        if (const auto p = readPosition(c, positions[i], {QT_TRANSLATE_NOOP("Issue", "position %1 of the %2"),
                                                          {count(size_t(i + 1)), words(type)}}))
            doors.push_back(*p);
        else
            complete = false;
    }
    if (!complete)
        return std::nullopt;
    return doors;
}

} // namespace musb::doc
