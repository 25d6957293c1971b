#pragma once
// A small valid home file (a hall and one private room) as JSON, and ways to break it.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "../issuestext.h"

#include <functional>

namespace musbtest {

/// GeoJSON's polygon [ring]. Not QJsonArray{ring}: clang makes that a copy of ring (CWG 1467).
inline QJsonArray polygonOf(const QJsonArray &ring)
{
    QJsonArray polygon;
    polygon.append(ring);
    return polygon;
}

inline QJsonArray ring(std::initializer_list<std::pair<double, double>> corners)
{
    QJsonArray points;
    for (const auto &[x, y] : corners)
        points.append(QJsonArray{x, y});
    points.append(points.first());
    return polygonOf(points);
}

inline QJsonObject regionFeature(const QString &id, const QString &cls, const QJsonArray &coordinates)
{
    return QJsonObject{{"type", "Feature"}, {"id", id},
                       {"properties", QJsonObject{{"kind", "region"}, {"name", id}, {"class", cls}}},
                       {"geometry", QJsonObject{{"type", "Polygon"}, {"coordinates", coordinates}}}};
}

/// Hall [0,4]², room p1 [4,8]×[0,4], a doorway between them at x = 4, resident r01 in p1.
inline QJsonObject smallHome()
{
    const QJsonObject musb{
        {"format", "musb-home"}, {"version", 1}, {"name", "Small"},
        {"room_classes", QJsonArray{QJsonObject{{"id", "common"}, {"name", "Common"}, {"spare_time_weight", 0.5}},
                                    QJsonObject{{"id", "private"}, {"name", "Private"}, {"spare_time_weight", 0.1},
                                                {"private", true}}}},
        {"own_room_weight", 0.4},
        {"robot", QJsonObject{{"speed", 0.6}, {"sensing_range", 1.8}, {"start_region", "hall"}}},
        {"parameters", QJsonObject{{"dt", 10}}}};
    const QJsonObject door{{"type", "Feature"}, {"id", "d1"},
                           {"properties", QJsonObject{{"kind", "doorway"}, {"between", QJsonArray{"hall", "p1"}}}},
                           {"geometry", QJsonObject{{"type", "LineString"},
                                                    {"coordinates", QJsonArray{QJsonArray{4, 1}, QJsonArray{4, 2}}}}}};
    const QJsonObject resident{
        {"id", "r01"}, {"name", "Alice"}, {"room", "p1"}, {"speed", 0.15},
        {"schedule", QJsonArray{QJsonObject{{"start", "08:00"}, {"end", "09:00"}, {"region", "hall"},
                                            {"available", true}, {"title", "Breakfast"}}}}};
    return QJsonObject{
        {"type", "FeatureCollection"}, {"musb", musb},
        {"features", QJsonArray{regionFeature("hall", "common", ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}})),
                                regionFeature("p1", "private", ring({{4, 0}, {8, 0}, {8, 4}, {4, 4}})), door}},
        {"residents", QJsonArray{resident}}};
}

/// Sets o[path…] (a path of object keys) to value.
inline void setMember(QJsonObject &o, const QStringList &path, const QJsonValue &value)
{
    if (path.size() == 1) {
        o[path.front()] = value;
        return;
    }
    QJsonObject inner = o[path.front()].toObject();
    setMember(inner, path.mid(1), value);
    o[path.front()] = inner;
}

/// A change of smallHome().
using Breakage = std::function<void(QJsonObject &)>;

inline void setRegionRing(QJsonObject &home, int index, const QJsonArray &coordinates)
{
    QJsonArray features = home["features"].toArray();
    QJsonObject f = features[index].toObject();
    QJsonObject g = f["geometry"].toObject();
    g["coordinates"] = coordinates;
    f["geometry"] = g;
    features[index] = f;
    home["features"] = features;
}

inline void setResidentMember(QJsonObject &home, const QString &key, const QJsonValue &value)
{
    QJsonArray residents = home["residents"].toArray();
    QJsonObject r = residents[0].toObject();
    r[key] = value;
    residents[0] = r;
    home["residents"] = residents;
}

using musb::test::describe;

inline QByteArray bytes(const QJsonObject &home) { return QJsonDocument(home).toJson(QJsonDocument::Compact); }

} // namespace musbtest
