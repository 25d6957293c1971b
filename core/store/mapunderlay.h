#pragma once
// The nav2 map drawn under a home's floor (SPEC §12), carried as bytes between files and the store.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>

namespace musb::store {

/// The map.yaml at HomeDocument::mapPath and the image it names, byte for byte.
struct MapUnderlay final
{
    QByteArray yaml;
    QString imageName; ///< the image's path relative to the yaml's folder
    QByteArray image;  ///< empty when the image could not be read

    friend bool operator==(const MapUnderlay &, const MapUnderlay &) = default;
};

/// Reads the map files of mapPath (relative to homeFile's folder). nullopt, with a warning, when
/// the yaml cannot be read; an unreadable image gives a map without image and a warning.
std::optional<MapUnderlay> readMapUnderlay(const QString &homeFile, const QString &mapPath, QStringList *warnings);

/// Writes the map files where homeFile's mapPath points. A file that exists with other bytes is
/// kept (a warning), never overwritten. False, with *error, when a file cannot be written.
bool writeMapUnderlay(const QString &homeFile, const QString &mapPath, const MapUnderlay &map,
                      QStringList *warnings, QString *error);

} // namespace musb::store
