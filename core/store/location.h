#pragma once
// Where a store lives: the `--db` argument, an SQLite file or a postgresql:// URL (SPEC §8, §10).

#include <QString>

namespace musb::store {

enum class Backend { Sqlite, Postgres };

/// A parsed `--db` value: a file path, or postgresql://user[:password]@host[:port]/dbname[?options].
struct Location final
{
    Backend backend = Backend::Sqlite;
    QString path;     ///< SQLite: the file, absolute
    QString host;     ///< PostgreSQL from here on
    int port = 5432;
    QString database;
    QString user;
    QString password; ///< from the URL, else PGPASSWORD; never shown
    QString options;  ///< libpq options of the URL's query ("sslmode=require;…")

    /// Throws StoreError for a URL that does not parse or names another scheme.
    static Location parse(const QString &text);
    /// The SQLite file in the user's data folder: <data>/musb-studio/musb.sqlite.
    static Location defaultSqlite();
    /// For messages: the path, or the URL without its password.
    QString display() const;
};

} // namespace musb::store
