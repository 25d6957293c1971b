#pragma once
// Where a home lives — a home file, a home in a care home's database, or nowhere yet — held by the
// document, so that `musb` and the studio open, save and reopen homes the same way.

#include <QString>

namespace musb::doc {

/// A home's place (Tiled's document file name, widened to the database of SPEC §8).
struct HomeLocation final
{
    enum class Kind {
        None,     ///< a new or generated home, not saved yet
        File,     ///< a home file (SPEC §3)
        Database, ///< a home of a database, by its stored name
    };
    Kind kind = Kind::None;
    QString path;       ///< the file; or the database (a file or a postgresql:// URL; empty: the user's own)
    QString homeName;   ///< in the database: the home's stored name
    qint64 version = 0; ///< in the database: the row version read or last saved (SPEC §8: stale saves are refused)

    static HomeLocation file(const QString &path);
    static HomeLocation database(const QString &db, const QString &homeName, qint64 version = 0);
    bool isFile() const { return kind == Kind::File; }
    bool isDatabase() const { return kind == Kind::Database; }
    bool operator==(const HomeLocation &) const = default;
};

/// The default home shipped with M-USB Studio (default-home.json), looked up in one order for
/// both front-ends: installed beside the running program (../share/musb-studio/floorplans, as an
/// installed or unpacked package has it), then in the configured install prefix, then in the
/// source tree (a build that was not installed). Empty if none exists.
QString defaultHomeFile();

} // namespace musb::doc
