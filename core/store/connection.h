#pragma once
// One Qt SQL connection of a Store: opened with the backend's settings, queries prepared with bound
// values, every failure turned into a StoreError.

#include "location.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QStringList>
#include <QVariantList>

namespace musb::store {

/// A uniquely named QSqlDatabase connection (one per Store, so stores in several threads or
/// processes never share one), closed and removed on destruction.
class Connection final
{
public:
    /// SQLite: checks the file's header before opening (missing, empty, not SQLite, truncated) and
    /// sets foreign keys and a busy timeout; creates the file only if create. PostgreSQL: connects.
    Connection(const Location &location, bool create);
    ~Connection();
    Connection(const Connection &) = delete;
    Connection &operator=(const Connection &) = delete;

    const Location &location() const { return m_location; }
    Backend backend() const { return m_location.backend; }
    bool isSqlite() const { return m_location.backend == Backend::Sqlite; }

    /// A prepared statement; bind with addBindValue() and run with exec(query).
    QSqlQuery prepare(const QString &sql) const;
    void exec(QSqlQuery &query) const;
    /// Prepares sql, binds values in order and runs it; constant sql (no values) runs directly.
    QSqlQuery exec(const QString &sql, const QVariantList &values = {}) const;
    /// The first column of the first row, or a null QVariant when there is no row.
    QVariant scalar(const QString &sql, const QVariantList &values = {}) const;

    /// The tables of the database (SQLite) or of its current schema (PostgreSQL).
    QStringList tables() const;
    /// SQLite: reads every page (PRAGMA quick_check) and throws Damaged unless all is well — the
    /// cost grows with the file, so only before writing. A no-op for PostgreSQL.
    void verify() const;
    /// Switches SQLite to write-ahead logging (persistent; a no-op for PostgreSQL). Only once the
    /// file is known to be ours and current: it rewrites the file's header.
    void enableWal() const;

    /// Throws the StoreError for a failed statement (what: the statement or its purpose).
    [[noreturn]] void fail(const QSqlError &error, const QString &what) const;

private:
    void openSqlite(bool create);
    void openPostgres();

    Location m_location;
    QString m_name;
    QSqlDatabase m_db;
};

} // namespace musb::store
