#include "homefilereader.h"

#include "jsonmembers.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include "model/validation.h"

#include <boost/geometry/algorithms/correct.hpp>

#include <cmath>
#include <limits>

namespace musb::doc {

namespace {

QString q(const std::string &s) { return QString::fromStdString(s); }

using musb::issuearg::count;
using musb::issuearg::text;

/// Line and column (both 1-based) of a byte offset, for JSON syntax errors.
std::pair<int, int> lineAndColumn(const QByteArray &text, qsizetype offset)
{
    int line = 1, column = 1;
    for (qsizetype i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) { // count characters, not bytes
            ++column;
        }
    }
    return {line, column};
}

} // namespace

double fileCoordinate(double v)
{
    if (!std::isfinite(v) || std::abs(v) > 1e12) // beyond any floor; left for validation to report
        return v;
    const double r = std::round(v * 1e6) / 1e6;
    return r == 0 ? 0 : r; // no "-0"
}

IssueText jsonType(const QJsonValue &v)
{
    switch (v.type()) {
    //: JSON's null, as it is written in the file
    case QJsonValue::Null: return {QT_TRANSLATE_NOOP("Issue", "null")};
    case QJsonValue::Bool: return {QT_TRANSLATE_NOOP("Issue", "a boolean")};
    case QJsonValue::Double: return {QT_TRANSLATE_NOOP("Issue", "a number")};
    case QJsonValue::String: return {QT_TRANSLATE_NOOP("Issue", "a string")};
    case QJsonValue::Array: return {QT_TRANSLATE_NOOP("Issue", "an array")};
    case QJsonValue::Object: return {QT_TRANSLATE_NOOP("Issue", "an object")};
    case QJsonValue::Undefined: break;
    }
    //: what a home file has where a member is missing
    return {QT_TRANSLATE_NOOP("Issue", "nothing")};
}

QString describeJsonType(const QJsonValue &v)
{
    return QString::fromStdString(jsonType(v).english());
}

IssueText fileTooLarge(qint64 bytes)
{
    return {QT_TRANSLATE_NOOP("Issue", "the file is %1 MiB; home files over %2 MiB are refused"),
            {musb::issuearg::number(double(bytes) / (1024 * 1024), 1), count(size_t(kMaxHomeFileBytes / (1024 * 1024)))}};
}

HomeFileReader::Context HomeFileReader::at(const QString &feature, const QString &object)
{
    return Context{feature, words(object)};
}

LoadResult HomeFileReader::read(const QByteArray &json)
{
    m_doc = HomeDocument{};
    m_issues.clear();
    if (json.size() > kMaxHomeFileBytes) {
        fault(QString(), fileTooLarge(json.size()));
        return {std::nullopt, m_issues};
    }
    if (json.trimmed().isEmpty()) {
        fault(QString(), {QT_TRANSLATE_NOOP("Issue", "the file is empty; a home file is a GeoJSON FeatureCollection")});
        return {std::nullopt, m_issues};
    }
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        const auto [line, column] = lineAndColumn(json, error.offset);
        //: %1 is the JSON parser's own words ("unterminated object")
        fault(QString(), {QT_TRANSLATE_NOOP("Issue", "not valid JSON: %1 at line %2, column %3"),
                          {words(error.errorString()), count(size_t(line)), count(size_t(column))}});
        return {std::nullopt, m_issues};
    }
    if (!doc.isObject()) {
        fault(QString(), {QT_TRANSLATE_NOOP("Issue", "not a GeoJSON FeatureCollection: the top level is %1, not an object"),
                          {jsonTypeArg(doc.isArray() ? QJsonValue(doc.array()) : QJsonValue())}});
        return {std::nullopt, m_issues};
    }
    if (!readTop(doc.object()))
        return {std::nullopt, m_issues};
    return {std::move(m_doc), m_issues};
}

bool HomeFileReader::readTop(const QJsonObject &top)
{
    const QJsonValue type = top.value(QLatin1String("type"));
    if (type.toString() != QLatin1String("FeatureCollection")) {
        fault(QStringLiteral("type"),
              type.isUndefined()
                  ? IssueText{QT_TRANSLATE_NOOP("Issue", "not a GeoJSON FeatureCollection: the member \"type\" is missing")}
                  : IssueText{QT_TRANSLATE_NOOP("Issue", "not a GeoJSON FeatureCollection: \"type\" is %1"),
                              {shortValueArg(type)}});
        return false;
    }
    const QJsonValue musb = top.value(QLatin1String("musb"));
    if (!musb.isObject()) {
        fault(QStringLiteral("musb"),
              musb.isUndefined()
                  ? IssueText{QT_TRANSLATE_NOOP("Issue", "not a musb home file: the FeatureCollection has no member \"musb\"")}
                  : IssueText{QT_TRANSLATE_NOOP("Issue", "not a musb home file: \"musb\" is %1, not an object"),
                              {jsonTypeArg(musb)}});
        return false;
    }
    if (!readMusb(musb.toObject()))
        return false;
    m_doc.extraTop = unknownMembers(top, {"type", "musb", "features", "residents"});
    const Context c{QStringLiteral("features"), text({QT_TRANSLATE_NOOP("Issue", "the FeatureCollection")})};
    if (const auto features = array(c, top, "features"))
        readFeatures(*features);
    else if (!top.contains(QLatin1String("features")))
        fault(QStringLiteral("features"), {QT_TRANSLATE_NOOP("Issue", "the FeatureCollection has no member \"features\"")});
    readResidents(top.value(QLatin1String("residents")));
    return true;
}

bool HomeFileReader::readMusb(const QJsonObject &musb)
{
    const QJsonValue format = musb.value(QLatin1String("format"));
    if (format.toString() != QLatin1String("musb-home")) {
        fault(QStringLiteral("musb.format"),
              format.isUndefined()
                  ? IssueText{QT_TRANSLATE_NOOP("Issue", "musb.format is missing; it must be \"musb-home\"")}
                  : IssueText{QT_TRANSLATE_NOOP("Issue", "musb.format is %1; it must be \"musb-home\""), {shortValueArg(format)}});
        return false;
    }
    const QJsonValue version = musb.value(QLatin1String("version"));
    if (!version.isDouble() || version.toDouble() != 1) {
        fault(QStringLiteral("musb.version"),
              version.isUndefined()
                  ? IssueText{QT_TRANSLATE_NOOP("Issue", "musb.version is missing; this program reads version 1")}
                  : IssueText{QT_TRANSLATE_NOOP("Issue", "musb.version %1 is not supported; this program reads version 1"),
                              {shortValueArg(version)}});
        return false;
    }
    if (const auto name = string(at(QStringLiteral("musb.name"), QStringLiteral("musb")), musb, "name"))
        m_doc.home.name = name->toStdString();
    readClasses(musb.value(QLatin1String("room_classes")));
    if (const auto w = number(at(QStringLiteral("musb.own_room_weight"), QStringLiteral("musb")), musb, "own_room_weight"))
        m_doc.home.ownRoomWeight = *w;
    if (const auto robot = object(at(QStringLiteral("musb.robot"), QStringLiteral("musb")), musb, "robot"))
        readRobot(*robot);
    if (const auto params = object(at(QStringLiteral("musb.parameters"), QStringLiteral("musb")), musb, "parameters"))
        readParameters(*params);
    if (const auto map = string(at(QStringLiteral("musb.map"), QStringLiteral("musb")), musb, "map"))
        m_doc.mapPath = *map;
    readLevels(musb.value(QLatin1String("levels")));
    m_doc.extraMusb = unknownMembers(musb, {"format", "version", "name", "room_classes", "own_room_weight",
                                            "robot", "parameters", "map", "levels"});
    return true;
}

void HomeFileReader::readIdentified(const QJsonValue &value, const QString &member, const char *what, const char *noun,
                                    const IdentifiedReader &read)
{
    if (!value.isArray()) {
        fault(member, {QT_TRANSLATE_NOOP("Issue", "%1 must be %2, not %3"), {words(member), text({what}), jsonTypeArg(value)}});
        return;
    }
    const QJsonArray items = value.toArray();
    for (qsizetype i = 0; i < items.size(); ++i) {
        const QString path = QStringLiteral("%1[%2]").arg(member).arg(i);
        if (!items[i].isObject()) {
            fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 must be an object, not %2"), {words(path), jsonTypeArg(items[i])}});
            continue;
        }
        const QJsonObject o = items[i].toObject();
        const auto id = string(at(path, path), o, "id");
        if (!id || id->isEmpty()) {
            if (!o.contains(QLatin1String("id")))
                fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 has no \"id\""), {words(path)}});
            else if (id)
                fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 has an empty \"id\""), {words(path)}});
            continue;
        }
        read(*id, o, Context{*id, text({noun, {quotedId(*id)}})});
    }
}

void HomeFileReader::readClasses(const QJsonValue &value)
{
    if (value.isUndefined()) {
        fault(QStringLiteral("musb.room_classes"), {QT_TRANSLATE_NOOP("Issue", "musb.room_classes is missing")});
        return;
    }
    readIdentified(value, QStringLiteral("musb.room_classes"), QT_TRANSLATE_NOOP("Issue", "an array"),
                   QT_TRANSLATE_NOOP("Issue", "room class %1"),
                   [this](const QString &id, const QJsonObject &o, const Context &c) {
        RoomClass rc;
        rc.id = id.toStdString();
        if (const auto name = string(c, o, "name"))
            rc.name = name->toStdString();
        if (const auto w = number(c, o, "spare_time_weight"))
            rc.spareTimeWeight = *w;
        else if (!o.contains(QLatin1String("spare_time_weight")))
            missing(c, "spare_time_weight");
        if (const auto p = boolean(c, o, "private"))
            rc.isPrivate = *p;
        if (const auto color = string(c, o, "color"))
            rc.color = color->toStdString();
        keep(m_doc.extraClass, id, unknownMembers(o, {"id", "name", "spare_time_weight", "private", "color"}));
        m_doc.home.classes.push_back(std::move(rc));
    });
}

void HomeFileReader::readRobot(const QJsonObject &robot)
{
    const auto member = [](const char *key) {
        return at(QStringLiteral("musb.robot.") + QLatin1String(key), QStringLiteral("musb.robot"));
    };
    if (const auto v = number(member("speed"), robot, "speed"))
        m_doc.home.params.robotSpeed = *v;
    if (const auto v = number(member("sensing_range"), robot, "sensing_range"))
        m_doc.home.params.sensingRange = *v;
    if (const auto v = string(member("start_region"), robot, "start_region"))
        m_doc.home.robotStartRegion = v->toStdString();
    m_doc.extraRobot = unknownMembers(robot, {"speed", "sensing_range", "start_region"});
}

void HomeFileReader::readParameters(const QJsonObject &params)
{
    Parameters &p = m_doc.home.params;
    const std::pair<const char *, double *> numbers[] = {
        {"dt", &p.dt}, {"analyzer_dt", &p.analyzerDt}, {"learned_slot", &p.learnedSlot},
        {"p_a", &p.pA}, {"a", &p.a}, {"b", &p.b}, {"gamma", &p.gamma}, {"alpha", &p.alpha},
        {"search_seconds_per_m2", &p.searchSecondsPerM2},
        {"search_detect_prob", &p.searchDetectProb}, {"dwell_minutes", &p.dwellMinutes},
    };
    const auto member = [](const char *key) {
        return at(QStringLiteral("musb.parameters.") + QLatin1String(key), QStringLiteral("musb.parameters"));
    };
    for (const auto &[key, target] : numbers)
        if (const auto v = number(member(key), params, key))
            *target = *v;
    for (const auto &[key, target] : {std::pair{"cooldown", &p.cooldown}, std::pair{"learned_min_days", &p.learnedMinDays}})
        if (const auto v = number(member(key), params, key)) {
            if (*v != std::trunc(*v) || std::abs(*v) > 1e6)
                fault(member(key), {QT_TRANSLATE_NOOP("Issue", "\"%1\" must be a whole number, not %2"),
                                    {words(QLatin1String(key)), words(QStringLiteral("%1").arg(*v))}}); // as the file has it
            else
                *target = static_cast<int>(*v);
        }
    if (const auto v = boolean(member("h_drives"), params, "h_drives"))
        p.hDrives = *v;
    m_doc.extraParameters = unknownMembers(params, {"dt", "analyzer_dt", "learned_slot", "p_a", "a", "b", "gamma",
                                                    "alpha", "cooldown", "search_seconds_per_m2", "h_drives",
                                                    "search_detect_prob", "dwell_minutes", "learned_min_days"});
}

void HomeFileReader::readFeatures(const QJsonArray &features)
{
    for (qsizetype i = 0; i < features.size(); ++i) {
        if (!features[i].isObject()) {
            const QString path = QStringLiteral("features[%1]").arg(i);
            fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 must be a GeoJSON Feature object, not %2"),
                         {words(path), jsonTypeArg(features[i])}});
            continue;
        }
        readFeature(features[i].toObject(), i);
    }
}

void HomeFileReader::readFeature(const QJsonObject &feature, qsizetype index)
{
    const QString path = QStringLiteral("features[%1]").arg(index);
    const QJsonValue idValue = feature.value(QLatin1String("id"));
    QString id;
    if (idValue.isString())
        id = idValue.toString();
    else if (idValue.isDouble() && idValue.toDouble() == std::trunc(idValue.toDouble()))
        id = QString::number(idValue.toInteger()); // GeoJSON allows numeric ids
    if (id.isEmpty()) {
        fault(path, idValue.isUndefined()
                        ? IssueText{QT_TRANSLATE_NOOP("Issue", "%1 has no \"id\"; every region and doorway needs one"),
                                    {words(path)}}
                        : IssueText{QT_TRANSLATE_NOOP("Issue", "%1 has the id %2; an id must be a non-empty string"),
                                    {words(path), shortValueArg(idValue)}});
        return;
    }
    const QJsonValue type = feature.value(QLatin1String("type"));
    if (type.toString() != QLatin1String("Feature"))
        fault(id, {QT_TRANSLATE_NOOP("Issue", "feature %1: \"type\" must be \"Feature\", not %2"),
                   {quotedId(id), shortValueArg(type)}});
    const QJsonValue propsValue = feature.value(QLatin1String("properties"));
    if (!propsValue.isObject()) {
        fault(id, {QT_TRANSLATE_NOOP("Issue", "feature %1 has %2 as \"properties\"; it needs an object with \"kind\""),
                   {quotedId(id), jsonTypeArg(propsValue)}}); // "nothing" when it is missing
        return;
    }
    const QJsonObject props = propsValue.toObject();
    const QJsonValue kind = props.value(QLatin1String("kind"));
    if (kind.toString() == QLatin1String("region"))
        readRegion(id, feature, props);
    else if (kind.toString() == QLatin1String("doorway"))
        readDoorway(id, feature, props);
    else if (kind.toString() == QLatin1String("lift"))
        readConnector(id, feature, props, Connector::Kind::Lift);
    else if (kind.toString() == QLatin1String("stairs"))
        readConnector(id, feature, props, Connector::Kind::Stairs);
    else if (kind.isUndefined())
        fault(id, {QT_TRANSLATE_NOOP("Issue",
                                     "feature %1 has no \"kind\"; it must be \"region\", \"doorway\", \"lift\" or \"stairs\""),
                   {quotedId(id)}});
    else
        fault(id, {QT_TRANSLATE_NOOP("Issue", "feature %1 has the unknown kind %2; it must be \"region\", \"doorway\", "
                                              "\"lift\" or \"stairs\""),
                   {quotedId(id), shortValueArg(kind)}});
}

void HomeFileReader::readRegion(const QString &id, const QJsonObject &feature, const QJsonObject &props)
{
    const Context c{id, text({QT_TRANSLATE_NOOP("Issue", "region %1"), {quotedId(id)}})};
    Region r;
    r.id = id.toStdString();
    if (const auto name = string(c, props, "name"))
        r.name = name->toStdString();
    if (const auto cls = string(c, props, "class")) // a missing class is validate()'s to report
        r.classId = cls->toStdString();
    if (const auto level = string(c, props, "level"))
        r.level = level->toStdString();
    if (const auto allowed = boolean(c, props, "robot_allowed"))
        r.robotAllowed = *allowed;
    readWindows(QT_TRANSLATE_NOOP("Issue", "region %1"), "robot_quiet", r.id, props.value(QLatin1String("robot_quiet")), m_doc.extraQuiet,
                r.robotQuiet);
    if (const auto geometry = object(c, feature, "geometry")) {
        if (auto polygon = readPolygon(c, *geometry))
            r.polygon = std::move(*polygon);
        keep(m_doc.extraGeometry, id, unknownMembers(*geometry, {"type", "coordinates"}));
    } else if (!feature.contains(QLatin1String("geometry"))) {
        missing(c, "geometry");
    }
    keep(m_doc.extraFeature, id, unknownMembers(feature, {"type", "id", "properties", "geometry"}));
    keep(m_doc.extraFeatureProperties, id,
         unknownMembers(props, {"kind", "name", "class", "level", "robot_allowed", "robot_quiet"}));
    m_doc.home.regions.push_back(std::move(r));
}

void HomeFileReader::readDoorway(const QString &id, const QJsonObject &feature, const QJsonObject &props)
{
    const Context c{id, text({QT_TRANSLATE_NOOP("Issue", "doorway %1"), {quotedId(id)}})};
    Doorway d;
    d.id = id.toStdString();
    // Without readable geometry the ends are NaN (Point does not initialise itself), so that
    // validation reports the doorway instead of reading indeterminate values.
    d.a = d.b = Point(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
    if (const auto between = array(c, props, "between")) {
        const bool ok = between->size() == 2 && between->at(0).isString() && between->at(1).isString();
        if (ok) {
            d.between[0] = between->at(0).toString().toStdString();
            d.between[1] = between->at(1).toString().toStdString();
        } else {
            fault(c, {QT_TRANSLATE_NOOP("Issue", "\"between\" must list exactly two region ids")});
        }
    } // a missing "between" is validate()'s to report
    if (const auto closed = boolean(c, props, "closed"))
        d.closed = *closed;
    if (const auto level = string(c, props, "level"))
        d.level = level->toStdString();
    if (const auto geometry = object(c, feature, "geometry")) {
        if (const auto segment = readSegment(c, *geometry)) {
            d.a = segment->first;
            d.b = segment->second;
        }
        keep(m_doc.extraGeometry, id, unknownMembers(*geometry, {"type", "coordinates"}));
    } else if (!feature.contains(QLatin1String("geometry"))) {
        missing(c, "geometry");
    }
    keep(m_doc.extraFeature, id, unknownMembers(feature, {"type", "id", "properties", "geometry"}));
    keep(m_doc.extraFeatureProperties, id, unknownMembers(props, {"kind", "between", "closed", "level"}));
    m_doc.home.doorways.push_back(std::move(d));
}

std::optional<Polygon> HomeFileReader::readPolygon(const Context &c, const QJsonObject &geometry)
{
    const QString type = geometry.value(QLatin1String("type")).toString();
    if (type != QLatin1String("Polygon")) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the geometry must be a Polygon, not %1"),
                  {type.isEmpty() ? jsonTypeArg(geometry.value(QLatin1String("type"))) : words(quote(type))}});
        return std::nullopt;
    }
    const QJsonValue coordinates = geometry.value(QLatin1String("coordinates"));
    if (!coordinates.isArray() || coordinates.toArray().isEmpty() || !coordinates.toArray().at(0).isArray()) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the Polygon's \"coordinates\" must be an array of rings, each an array of [x, y]")});
        return std::nullopt;
    }
    const QJsonArray rings = coordinates.toArray();
    if (rings.size() > 1)
        fault(c, rings.size() == 2
                     ? IssueText{QT_TRANSLATE_NOOP("Issue", "the polygon has a hole; holes are not supported in version 1")}
                     : IssueText{QT_TRANSLATE_NOOP("Issue", "the polygon has %1 holes; holes are not supported in version 1"),
                                 {count(size_t(rings.size() - 1))}});
    const QJsonArray outer = rings.at(0).toArray();
    if (outer.size() > qsizetype(kMaxPolygonVertices) + 1) { // the ring repeats its first position
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the outer ring has %1 positions; a region may have at most %2 corners"),
                  {count(size_t(outer.size())), count(kMaxPolygonVertices)}});
        return std::nullopt;
    }
    Polygon polygon;
    bool complete = true;
    for (qsizetype i = 0; i < outer.size(); ++i) {
        if (const auto p = readPosition(c, outer[i], {QT_TRANSLATE_NOOP("Issue", "position %1 of the outer ring"),
                                                      {count(size_t(i + 1))}}))
            polygon.outer().push_back(*p);
        else
            complete = false;
    }
    if (outer.size() < 4) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the outer ring has %1 positions; a ring needs at least 4 (the first repeated last)"),
                  {count(size_t(outer.size()))}});
        return std::nullopt;
    }
    if (!complete)
        return std::nullopt;
    boost::geometry::correct(polygon); // counter-clockwise, closed
    return polygon;
}

std::optional<std::pair<Point, Point>> HomeFileReader::readSegment(const Context &c, const QJsonObject &geometry)
{
    const QString type = geometry.value(QLatin1String("type")).toString();
    if (type != QLatin1String("LineString")) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the geometry must be a LineString of 2 positions, not %1"),
                  {type.isEmpty() ? jsonTypeArg(geometry.value(QLatin1String("type"))) : words(quote(type))}});
        return std::nullopt;
    }
    const QJsonValue coordinates = geometry.value(QLatin1String("coordinates"));
    if (!coordinates.isArray() || coordinates.toArray().size() != 2) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "the LineString must have exactly 2 positions, not %1"),
                  {coordinates.isArray() ? count(size_t(coordinates.toArray().size())) : jsonTypeArg(coordinates)}});
        return std::nullopt;
    }
    const QJsonArray line = coordinates.toArray();
    const auto a = readPosition(c, line[0], {QT_TRANSLATE_NOOP("Issue", "position 1 of the LineString")});
    const auto b = readPosition(c, line[1], {QT_TRANSLATE_NOOP("Issue", "position 2 of the LineString")});
    if (!a || !b)
        return std::nullopt;
    return std::pair{*a, *b};
}

std::optional<Point> HomeFileReader::readPosition(const Context &c, const QJsonValue &v, const IssueText &what)
{
    // RFC 7946 allows a third (altitude) value; a floor is planar, so it is ignored.
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() < 2 || !a[0].isDouble() || !a[1].isDouble()) {
        fault(c, {QT_TRANSLATE_NOOP("Issue", "%1 must be [x, y] with two numbers, not %2"),
                  {text(what), v.isArray() ? words(QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Compact)))
                                           : jsonTypeArg(v)}});
        return std::nullopt;
    }
    return Point(fileCoordinate(a[0].toDouble()), fileCoordinate(a[1].toDouble()));
}

void HomeFileReader::readWindows(const char *owner, const char *member, const std::string &ownerId,
                                 const QJsonValue &value, QHash<QString, QJsonObject> &extras,
                                 std::vector<TimeWindow> &windows)
{
    const QString id = q(ownerId);
    if (value.isUndefined())
        return;
    const IssueArg ownerArg = text({owner, {quotedId(id)}});
    if (!value.isArray()) {
        fault(Context{id, ownerArg}, {QT_TRANSLATE_NOOP("Issue", "\"%1\" must be an array of {\"start\", \"end\"}, not %2"),
                                      {words(QLatin1String(member)), jsonTypeArg(value)}});
        return;
    }
    const QJsonArray items = value.toArray();
    for (qsizetype i = 0; i < items.size(); ++i) {
        //: %1 is a region or a lift, %2 the member of the file ("robot_quiet"), %3 the window's number
        const Context c{id, text({QT_TRANSLATE_NOOP("Issue", "%1, %2 window %3"),
                                  {ownerArg, words(QLatin1String(member)), count(size_t(i + 1))}})};
        if (!items[i].isObject()) {
            fault(c, {QT_TRANSLATE_NOOP("Issue", "must be an object {\"start\", \"end\"}, not %1"), {jsonTypeArg(items[i])}});
            continue;
        }
        const QJsonObject o = items[i].toObject();
        const auto start = time(c, o, "start", true);
        const auto end = time(c, o, "end", true);
        if (!start || !end)
            continue;
        keep(extras, HomeDocument::itemKey(ownerId, qsizetype(windows.size())), unknownMembers(o, {"start", "end"}));
        windows.push_back(TimeWindow{*start, *end});
    }
}

void HomeFileReader::readResidents(const QJsonValue &value)
{
    if (value.isUndefined())
        return;
    if (!value.isArray()) {
        fault(QStringLiteral("residents"),
              {QT_TRANSLATE_NOOP("Issue", "\"residents\" must be an array, not %1"), {jsonTypeArg(value)}});
        return;
    }
    const QJsonArray residents = value.toArray();
    for (qsizetype i = 0; i < residents.size(); ++i) {
        if (!residents[i].isObject()) {
            const QString path = QStringLiteral("residents[%1]").arg(i);
            fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 must be an object, not %2"), {words(path), jsonTypeArg(residents[i])}});
            continue;
        }
        readResident(residents[i].toObject(), i);
    }
}

void HomeFileReader::readResident(const QJsonObject &o, qsizetype index)
{
    const QString path = QStringLiteral("residents[%1]").arg(index);
    const auto id = string(at(path, path), o, "id");
    if (!id || id->isEmpty()) {
        if (!id && !o.contains(QLatin1String("id")))
            fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 has no \"id\""), {words(path)}});
        else if (id)
            fault(path, {QT_TRANSLATE_NOOP("Issue", "%1 has an empty \"id\""), {words(path)}});
        return;
    }
    const Context c{*id, text({QT_TRANSLATE_NOOP("Issue", "resident %1"), {quotedId(*id)}})};
    Resident p;
    p.id = id->toStdString();
    if (const auto name = string(c, o, "name"))
        p.name = name->toStdString();
    if (const auto room = string(c, o, "room")) // a missing room is validate()'s to report
        p.room = room->toStdString();
    if (const auto speed = number(c, o, "speed"))
        p.speed = *speed;
    if (const auto stairs = boolean(c, o, "stairs"))
        p.stairs = *stairs;
    if (const auto schedule = array(c, o, "schedule")) {
        for (qsizetype i = 0; i < schedule->size(); ++i) {
            if (schedule->at(i).isObject())
                readScheduleItem(p, schedule->at(i).toObject(), i);
            else
                fault(c, {QT_TRANSLATE_NOOP("Issue", "schedule item %1 must be an object, not %2"),
                          {count(size_t(i + 1)), jsonTypeArg(schedule->at(i))}});
        }
    }
    if (const auto absent = array(c, o, "absent")) {
        for (qsizetype i = 0; i < absent->size(); ++i) {
            if (absent->at(i).isObject())
                readAbsence(p, absent->at(i).toObject(), i);
            else
                fault(c, {QT_TRANSLATE_NOOP("Issue", "absence %1 must be an object, not %2"),
                          {count(size_t(i + 1)), jsonTypeArg(absent->at(i))}});
        }
    }
    keep(m_doc.extraResident, *id, unknownMembers(o, {"id", "name", "room", "speed", "stairs", "schedule", "absent"}));
    m_doc.home.residents.push_back(std::move(p));
}

void HomeFileReader::readScheduleItem(Resident &p, const QJsonObject &o, qsizetype index)
{
    const QString title = o.value(QLatin1String("title")).toString();
    const IssueArg resident = quotedId(q(p.id));
    const Context c{q(p.id), title.isEmpty()
                                 ? text({QT_TRANSLATE_NOOP("Issue", "resident %1, schedule item %2"),
                                         {resident, count(size_t(index + 1))}})
                                 : text({QT_TRANSLATE_NOOP("Issue", "resident %1, schedule item %2 (%3)"),
                                         {resident, count(size_t(index + 1)), words(title)}})};
    ScheduleItem item;
    const auto start = time(c, o, "start", true);
    const auto end = time(c, o, "end", true);
    if (const auto region = string(c, o, "region")) // a missing region is validate()'s to report
        item.region = region->toStdString();
    if (const auto available = boolean(c, o, "available"))
        item.available = *available;
    if (const auto t = string(c, o, "title"))
        item.title = t->toStdString();
    if (const auto days = array(c, o, "days")) {
        for (const QJsonValue &d : *days) {
            const auto day = d.isString() ? parseWeekday(d.toString().toStdString()) : std::nullopt;
            if (day)
                item.days.push_back(*day);
            else
                fault(c, {QT_TRANSLATE_NOOP("Issue", "%1 is not a weekday; use \"mon\", \"tue\", \"wed\", \"thu\", \"fri\", "
                                                     "\"sat\" or \"sun\""),
                          {shortValueArg(d)}});
        }
    }
    item.date = date(c, o, "date", false);
    if (o.contains(QLatin1String("days")) && o.contains(QLatin1String("date")))
        fault(c, {QT_TRANSLATE_NOOP("Issue", "has both \"days\" and \"date\"; an item recurs on weekdays or falls on one date")});
    if (!start || !end)
        return; // without its times the item cannot be placed in the day
    item.start = *start;
    item.end = *end;
    keep(m_doc.extraScheduleItem, HomeDocument::itemKey(p.id, qsizetype(p.schedule.size())),
         unknownMembers(o, {"start", "end", "region", "available", "title", "days", "date"}));
    p.schedule.push_back(std::move(item));
}

void HomeFileReader::readAbsence(Resident &p, const QJsonObject &o, qsizetype index)
{
    const Context c{q(p.id), text({QT_TRANSLATE_NOOP("Issue", "resident %1, absence %2"),
                                   {quotedId(q(p.id)), count(size_t(index + 1))}})};
    const auto from = date(c, o, "from", true);
    const auto to = date(c, o, "to", true);
    Absence a;
    if (const auto reason = string(c, o, "reason"))
        a.reason = reason->toStdString();
    if (!from || !to)
        return;
    a.from = *from;
    a.to = *to;
    keep(m_doc.extraAbsence, HomeDocument::itemKey(p.id, qsizetype(p.absent.size())),
         unknownMembers(o, {"from", "to", "reason"}));
    p.absent.push_back(std::move(a));
}

std::optional<QString> HomeFileReader::string(const Context &c, const QJsonObject &o, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isString()) {
        wrongType(c, key, QT_TRANSLATE_NOOP("Issue", "a string"), v);
        return std::nullopt;
    }
    return v.toString();
}

std::optional<double> HomeFileReader::number(const Context &c, const QJsonObject &o, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isDouble()) {
        wrongType(c, key, QT_TRANSLATE_NOOP("Issue", "a number"), v);
        return std::nullopt;
    }
    return v.toDouble();
}

std::optional<bool> HomeFileReader::boolean(const Context &c, const QJsonObject &o, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isBool()) {
        wrongType(c, key, QT_TRANSLATE_NOOP("Issue", "true or false"), v);
        return std::nullopt;
    }
    return v.toBool();
}

std::optional<QJsonArray> HomeFileReader::array(const Context &c, const QJsonObject &o, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isArray()) {
        wrongType(c, key, QT_TRANSLATE_NOOP("Issue", "an array"), v);
        return std::nullopt;
    }
    return v.toArray();
}

std::optional<QJsonObject> HomeFileReader::object(const Context &c, const QJsonObject &o, const char *key)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return std::nullopt;
    if (!v.isObject()) {
        wrongType(c, key, QT_TRANSLATE_NOOP("Issue", "an object"), v);
        return std::nullopt;
    }
    return v.toObject();
}

std::optional<Seconds> HomeFileReader::time(const Context &c, const QJsonObject &o, const char *key, bool required)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required)
            missing(c, key);
        return std::nullopt;
    }
    const auto t = v.isString() ? parseTimeOfDay(v.toString().toStdString()) : std::nullopt;
    if (!t)
        fault(c, {QT_TRANSLATE_NOOP("Issue", "\"%1\" is %2; a time is \"HH:MM\" or \"HH:MM:SS\" between 00:00 and 24:00"),
                  {words(QLatin1String(key)), shortValueArg(v)}});
    return t;
}

std::optional<Date> HomeFileReader::date(const Context &c, const QJsonObject &o, const char *key, bool required)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required)
            missing(c, key);
        return std::nullopt;
    }
    const auto d = v.isString() ? Date::parse(v.toString().toStdString()) : std::nullopt;
    if (!d)
        fault(c, {QT_TRANSLATE_NOOP("Issue", "\"%1\" is %2; a date is \"YYYY-MM-DD\" and must exist in the calendar"),
                  {words(QLatin1String(key)), shortValueArg(v)}});
    return d;
}

void HomeFileReader::missing(const Context &c, const char *key)
{
    fault(c, {QT_TRANSLATE_NOOP("Issue", "\"%1\" is missing"), {words(QLatin1String(key))}});
}

void HomeFileReader::wrongType(const Context &c, const char *key, const char *expected, const QJsonValue &v)
{
    if (v.isString() || v.isDouble() || v.isBool())
        //: %3 is the type the file has and %4 its value: "a string "1""
        fault(c, {QT_TRANSLATE_NOOP("Issue", "\"%1\" must be %2, not %3 %4"),
                  {words(QLatin1String(key)), text({expected}), jsonTypeArg(v), words(shortValue(v))}});
    else
        fault(c, {QT_TRANSLATE_NOOP("Issue", "\"%1\" must be %2, not %3"),
                  {words(QLatin1String(key)), text({expected}), jsonTypeArg(v)}});
}

void HomeFileReader::fault(const QString &feature, IssueText message)
{
    m_issues.push_back(Issue::error(feature.toStdString(), std::move(message)));
}

void HomeFileReader::fault(const Context &c, IssueText message)
{
    if (c.object.kind == IssueArg::Kind::Words && c.object.value.empty()) {
        fault(c.feature, std::move(message));
        return;
    }
    //: a fault after the part of the home file it is in: "region "hall": …"
    fault(c.feature, {QT_TRANSLATE_NOOP("Issue", "%1: %2"), {c.object, text(std::move(message))}});
}

} // namespace musb::doc
