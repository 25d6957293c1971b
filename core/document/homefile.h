#pragma once
// Home files (SPEC §9): a GeoJSON FeatureCollection with the musb foreign members, read into a
// HomeDocument with one Issue per parse fault, and written back deterministically and atomically.

#include "document/homedocument.h"
#include "model/issue.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace musb::doc {

/// What reading a home file gives: the document (as far as it could be read) and its parse faults.
///
/// document is empty only for faults of the whole file (unreadable, not JSON, not a musb-home
/// FeatureCollection, wrong version, too large). Otherwise it holds everything that could be read;
/// a member with a fault is skipped (or takes its default) so that musb::validate() can still
/// report the home's further faults. Callers treat the home as unusable when issues has errors.
/// Messages name the feature but not the file: the caller prefixes the file name.
struct LoadResult final
{
    std::optional<HomeDocument> document;
    musb::Issues issues;

    bool ok() const { return document.has_value() && !musb::hasErrors(issues); }
};

/// Files larger than this are refused unread (SPEC §9: bad input never crashes).
constexpr qint64 kMaxHomeFileBytes = 64 * 1024 * 1024;

/// Reads and parses a home file; never throws.
LoadResult loadHomeFile(const QString &path);
/// Parses home file contents. sourceName is kept for the caller's messages and is not used in them.
LoadResult parseHome(const QByteArray &json, const QString &sourceName = {});

/// The file's bytes: indented, members in a fixed order, positions on one line, coordinates with
/// at most 6 decimals, times "HH:MM" (or "HH:MM:SS" when not whole minutes). Same document, same bytes.
QByteArray serializeHome(const HomeDocument &doc);
/// Writes atomically (QSaveFile): on failure the old file is left untouched and *error says why.
bool saveHomeFile(const HomeDocument &doc, const QString &path, QString *error = nullptr);

/// The home's geometry and schedule faults (musb::validate); parse faults come from loading.
musb::Issues checkHome(const HomeDocument &doc);

/// A document with no unknown members around a Home (e.g. a generated one).
HomeDocument documentFor(musb::Home home);

} // namespace musb::doc
