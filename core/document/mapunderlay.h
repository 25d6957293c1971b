#pragma once
// The nav2 map drawn under a home's floor (SPEC §12), as bytes that travel with the home between
// files, the database and the studio.

#include "navmap.h"

#include "model/issue.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace musb::doc {

struct HomeDocument;

/// A map.yaml and the image it names, byte for byte.
struct MapUnderlay final
{
    QByteArray yaml;
    QString imageName; ///< the image's path relative to the yaml's folder
    QByteArray image;

    friend bool operator==(const MapUnderlay &, const MapUnderlay &) = default;
};

/// Reads the yaml at mapPath (relative to homeFile's folder, or absolute) and the image it names.
/// nullopt, with *why naming the file and the reason, when either cannot be read or they are no
/// nav2 map that can be drawn.
std::optional<MapUnderlay> readMapUnderlay(const QString &homeFile, const QString &mapPath, QString *why);

/// The underlay a document draws: the copy it carries (a home from the database, or a map just
/// chosen), else the yaml at its mapPath relative to homeFile.
NavMapResult loadUnderlay(const HomeDocument &document, const QString &homeFile);

/// The underlay of level index: the copy the document carries for it (levelMaps), else the yaml
/// at the level's map relative to homeFile; level 0 without a map of its own draws musb.map
/// (loadUnderlay). Empty (no map, no error) for a level that names none.
NavMapResult loadLevelUnderlay(const HomeDocument &document, int level, const QString &homeFile);

/// Reads the map files of every level that names one (relative to homeFile) into levelMaps, as
/// a home is about to be stored. Returns a line per map that cannot be read, naming the level.
QStringList readLevelMaps(HomeDocument &document, const QString &homeFile);

/// A map that is missing, unreadable or invalid, as a warning of the feature "musb.map" naming
/// the file and why; nothing for a home without map. homeFile: where a file home lies (empty
/// for a home of the database or one not saved yet).
musb::Issues checkMap(const HomeDocument &document, const QString &homeFile);

/// Writes the map beside homeFile under names of its own, <name>.map.yaml and <name>.map.<image
/// suffix> (the yaml's "image" set to the latter), replacing older files of those names, and
/// returns the musb.map that homeFile must carry. nullopt and *error if a file cannot be written.
/// With a tag (a level's id), <name>.<tag>.map.yaml and its image: a level's own map.
std::optional<QString> writeMapBeside(const QString &homeFile, const MapUnderlay &map, QString *error,
                                      const QString &tag = {});

/// Makes the document's map reachable from a home file about to be written at homeFile: a copy it
/// carries goes beside it (writeMapBeside); a path relative to the file it came from (fromFile)
/// or an absolute one becomes relative to homeFile (SPEC §9); every level's map alike (SPEC §14),
/// a level's carried copy (levelMaps) written beside it under the level's tag. False, with
/// *error, if a map cannot be written.
bool placeMapFor(HomeDocument &document, const QString &fromFile, const QString &homeFile, QString *error);

} // namespace musb::doc
