#pragma once
// A home as the document layer holds it: the planner's Home plus everything of the file that the
// planner does not use (unknown members, the map underlay), so that a round trip loses nothing.

#include "mapunderlay.h"
#include "model/home.h"

#include <QHash>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace musb::doc {

/// The home model of a file or a database row, lossless for everything the file format holds.
///
/// Every extra* object holds the members of one JSON object of the file that the loader did not
/// understand, verbatim; the writer puts them back into the same object. Keys of the hashes:
/// - extraFeature, extraFeatureProperties, extraGeometry: the feature id;
/// - extraQuiet: "region-id#index" (index into Region::robotQuiet);
/// - extraClass: the room class id;
/// - extraResident: the resident id;
/// - extraScheduleItem: "resident-id#index" (index into Resident::schedule);
/// - extraAbsence: "resident-id#index" (index into Resident::absent);
/// - extraLevel: the level id (an entry of musb.levels);
/// - extraStop: "connector-id#index" (index into Connector::stops);
/// - extraOutOfService: "connector-id#index" (index into Connector::outOfService).
/// A lift or staircase is a feature: its own members go into extraFeature and its siblings.
/// Empty objects are never stored, so two documents compare equal member by member.
struct HomeDocument final
{
    musb::Home home;
    QJsonObject extraTop;        ///< of the FeatureCollection
    QJsonObject extraMusb;       ///< of "musb"
    QJsonObject extraRobot;      ///< of "musb.robot"
    QJsonObject extraParameters; ///< of "musb.parameters"
    QHash<QString, QJsonObject> extraFeature;           ///< of the feature object itself
    QHash<QString, QJsonObject> extraFeatureProperties; ///< of its "properties"
    QHash<QString, QJsonObject> extraGeometry;          ///< of its "geometry"
    QHash<QString, QJsonObject> extraQuiet;
    QHash<QString, QJsonObject> extraClass;
    QHash<QString, QJsonObject> extraResident;
    QHash<QString, QJsonObject> extraScheduleItem;
    QHash<QString, QJsonObject> extraAbsence;
    QHash<QString, QJsonObject> extraLevel;
    QHash<QString, QJsonObject> extraStop;
    QHash<QString, QJsonObject> extraOutOfService;
    /// musb.map: path of a nav2 map.yaml relative to the home file (empty if none).
    QString mapPath;
    /// The map's own bytes, where the home carries them: read from the database with the home,
    /// or taken when the map was chosen in the studio; saved with the home to the database. A
    /// home file refers to its map by mapPath alone (documentDifference compares mapPath only).
    std::optional<MapUnderlay> map;
    /// Each level's own map (musb.levels[].map, SPEC §14) as bytes, by level id, where the home
    /// carries them as it carries `map`: from the database, or chosen in the studio. A level
    /// without an entry is drawn from its path; an entry for a level that names no map, or for
    /// no level of the home, is dropped on save.
    QHash<QString, MapUnderlay> levelMaps;

    /// The key of an indexed sub-object in the extra* hashes: "owner#index".
    static QString itemKey(const std::string &owner, qsizetype index)
    {
        return QString::fromStdString(owner) + QLatin1Char('#') + QString::number(index);
    }

    /// Moves every unknown member kept for feature `from` (feature, properties, geometry,
    /// robot_quiet windows; a connector's stops and out_of_service windows) to the id `to`, as a
    /// rename in the editor needs.
    void renameFeatureExtras(const QString &from, const QString &to);
    /// Moves every unknown member kept for resident `from` (resident, schedule items, absences).
    void renameResidentExtras(const QString &from, const QString &to);
};

/// The first difference between two documents (the Home member by member, then the unknown
/// members and the map path), or nullopt if they are equal: round trips are checked with it.
std::optional<QString> documentDifference(const HomeDocument &a, const HomeDocument &b);

} // namespace musb::doc
