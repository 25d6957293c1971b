#pragma once
// The home model in normalised tables (homes, levels, room_classes, regions, doorways, connectors
// with connector_stops, residents, schedule_items, absences, map_underlays,
// level_map_underlays), written and read back
// losslessly.

#include "mapunderlay.h"

#include "document/homedocument.h"

#include <QByteArray>
#include <QHash>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

namespace musb::store {

class Connection;

/// Writes a HomeDocument's rows and reads them back; the caller holds the transaction. Unknown
/// members go, as JSON text, into the row they belong to (or homes.extra_other if none).
class HomeTables final
{
public:
    using Progress = std::function<void(qsizetype done, qsizetype total)>;

    explicit HomeTables(const Connection &connection) : m_connection(connection) {}

    /// A new homes row at version 1; returns its id.
    qint64 insertHome(const doc::HomeDocument &document, const QString &identity, qint64 nowMs) const;
    /// Rewrites the homes row and bumps its version — if it still has expectedVersion, when given.
    /// False when it had another version (nothing written).
    bool updateHome(qint64 id, const doc::HomeDocument &document, const QString &identity, qint64 nowMs,
                    std::optional<qint64> expectedVersion) const;
    /// Replaces the home's levels, classes, regions, doorways, connectors, residents, schedules and
    /// absences.
    void writeContents(qint64 id, const doc::HomeDocument &document, const Progress &progress = {}) const;
    /// Replaces (or, with nullopt, removes) the home's map underlay.
    void writeMap(qint64 id, const std::optional<MapUnderlay> &map) const;
    /// Replaces the copies of the levels' own maps (SPEC §14), by level id.
    void writeLevelMaps(qint64 id, const QHash<QString, MapUnderlay> &maps) const;
    /// Replaces one level's copy.
    void writeLevelMap(qint64 id, const QString &level, const MapUnderlay &map) const;
    /// Removes these levels' copies.
    void removeLevelMaps(qint64 id, const QStringList &levels) const;

    /// What a save compares a stored map with, without reading its image.
    struct MapDigest final
    {
        QByteArray yaml;
        QString imageName;
        QByteArray imageSha256; ///< hex; empty for a copy an older program stored
        /// Whether map is this copy (never for a copy without a digest: it is written again).
        bool isOf(const MapUnderlay &map) const;
    };
    std::optional<MapDigest> mapDigest(qint64 id) const;
    QHash<QString, MapDigest> levelMapDigests(qint64 id) const;

    /// The document of home id; throws StoreError (Damaged) for rows that do not hold.
    doc::HomeDocument read(qint64 id) const;
    std::optional<MapUnderlay> readMap(qint64 id) const;
    QHash<QString, MapUnderlay> readLevelMaps(qint64 id) const;

private:
    /// One level's copy, where it has none yet.
    void insertLevelMap(qint64 id, const QString &level, const MapUnderlay &map) const;
    // Levels, lifts and stairs (SPEC §14), in hometableslevels.cpp.
    void writeLevels(qint64 id, const doc::HomeDocument &document, const std::function<void()> &row) const;
    void readLevels(qint64 id, doc::HomeDocument &document) const;
    void readConnectors(qint64 id, doc::HomeDocument &document) const;
    void readClasses(qint64 id, doc::HomeDocument &document) const;
    void readRegions(qint64 id, doc::HomeDocument &document) const;
    void readDoorways(qint64 id, doc::HomeDocument &document) const;
    void readResidents(qint64 id, doc::HomeDocument &document) const;
    void readScheduleItems(qint64 id, doc::HomeDocument &document) const;
    void readAbsences(qint64 id, doc::HomeDocument &document) const;

    const Connection &m_connection;
};

} // namespace musb::store
