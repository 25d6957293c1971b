#pragma once
// A home as the document layer holds it: the planner's Home plus everything of the file that the
// planner does not use (unknown members, the map underlay), so that a round trip loses nothing.

#include "planner/home.h"

#include <QJsonObject>
#include <QString>
#include <QHash>

namespace musb::doc {

/// The home model of a file or a database row, lossless for everything the file format holds.
struct HomeDocument final
{
    musb::Home home;
    /// Unknown members, kept verbatim: of the FeatureCollection, of "musb", of each feature
    /// (keyed by feature id; the feature object minus what we understand, properties included),
    /// of each room class, resident and schedule item (keyed "resident-id" and "resident-id#index").
    QJsonObject extraTop;
    QJsonObject extraMusb;
    QHash<QString, QJsonObject> extraFeature;
    QHash<QString, QJsonObject> extraFeatureProperties;
    QHash<QString, QJsonObject> extraClass;
    QHash<QString, QJsonObject> extraResident;
    QHash<QString, QJsonObject> extraScheduleItem;
    /// musb.map: path of a nav2 map.yaml relative to the home file (empty if none).
    QString mapPath;
};

} // namespace musb::doc
