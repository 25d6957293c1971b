#include "schema.h"

#include "connection.h"
#include "storeerror.h"
#include "transaction.h"

#include <QFile>
#include <QRegularExpression>

namespace musb::store {

namespace {

QString scriptPath(int version)
{
    return QStringLiteral(":/musb/store/schema/v%1.sql").arg(version);
}

QString script(int version)
{
    QFile file(scriptPath(version));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(file.readAll());
}

/// The dialect of one script: the placeholders of an auto-numbered key and of a byte string.
QString expand(QString text, Backend backend)
{
    const bool sqlite = backend == Backend::Sqlite;
    text.replace(QStringLiteral("{{ID}}"), sqlite ? QStringLiteral("INTEGER PRIMARY KEY") : QStringLiteral("BIGSERIAL PRIMARY KEY"));
    text.replace(QStringLiteral("{{BLOB}}"), sqlite ? QStringLiteral("BLOB") : QStringLiteral("BYTEA"));
    return text;
}

void setVersion(const Connection &connection, int version)
{
    QSqlQuery update = connection.exec(QStringLiteral("UPDATE musb_meta SET value = ? WHERE key = 'schema_version'"),
                                       {QString::number(version)});
    if (update.numRowsAffected() == 0)
        connection.exec(QStringLiteral("INSERT INTO musb_meta (key, value) VALUES ('schema_version', ?)"),
                        {QString::number(version)});
}

void lockForMigration(const Connection &connection)
{
    // Two programs opening a fresh PostgreSQL database at once: the second waits, then sees v.
    // (SQLite's BEGIN IMMEDIATE already serialises them.)
    if (!connection.isSqlite())
        connection.exec(QStringLiteral("SELECT pg_advisory_xact_lock(?)"), {qint64(0x6d757362)}); // "musb"
}

void upgrade(const Connection &connection, int from, int to)
{
    for (int v = from + 1; v <= to; ++v) {
        for (const QString &statement : Schema::statements(v, connection.backend()))
            connection.exec(statement);
        setVersion(connection, v);
    }
}

} // namespace

int Schema::latest()
{
    static const int version = [] {
        int v = 0;
        while (QFile::exists(scriptPath(v + 1)))
            ++v;
        return v;
    }();
    return version;
}

QStringList Schema::statements(int version, Backend backend)
{
    static const QRegularExpression comment(QStringLiteral("--[^\n]*"));
    static const QRegularExpression end(QStringLiteral(";\\s*(\n|$)"));
    QStringList result;
    for (const QString &part : expand(script(version), backend).remove(comment).split(end)) {
        const QString statement = part.trimmed();
        if (!statement.isEmpty())
            result << statement;
    }
    return result;
}

int Schema::version(const Connection &connection)
{
    const QStringList tables = connection.tables();
    const QString display = connection.location().display();
    if (!tables.contains(QLatin1String(kMetaTable))) {
        if (tables.isEmpty())
            return 0;
        throw StoreError(StoreError::Kind::Damaged,
                         QStringLiteral("%1 is not an M-USB Studio database (it has tables, but no %2)")
                             .arg(display, QLatin1String(kMetaTable)));
    }
    const QVariant value = connection.scalar(QStringLiteral("SELECT value FROM musb_meta WHERE key = 'schema_version'"));
    bool ok = false;
    const int version = value.toString().toInt(&ok);
    if (!ok || version < 1)
        throw StoreError(StoreError::Kind::Damaged,
                         QStringLiteral("%1 has no valid schema version (%2)").arg(display, value.toString()));
    return version;
}

int Schema::migrate(const Connection &connection, bool create)
{
    const QString display = connection.location().display();
    const auto refuseNewer = [&](int version) {
        return StoreError(StoreError::Kind::Newer,
                          QStringLiteral("%1 has schema version %2, newer than this program's %3: it was written "
                                         "by a newer M-USB Studio and is left untouched; update the program")
                              .arg(display)
                              .arg(version)
                              .arg(latest()));
    };
    int version = Schema::version(connection);
    if (version > latest())
        throw refuseNewer(version);
    if (version == latest())
        return version;
    if (version == 0 && !create)
        throw StoreError(StoreError::Kind::Unavailable,
                         QStringLiteral("%1 holds no M-USB Studio database yet").arg(display));
    Transaction transaction(connection);
    lockForMigration(connection);
    version = Schema::version(connection); // another program may have got here first
    if (version > latest())
        throw refuseNewer(version);
    const QString step = version == 0 ? QStringLiteral("creating the schema (version %1) in %2").arg(latest()).arg(display)
                                      : QStringLiteral("upgrading %1 from schema version %2 to %3").arg(display).arg(version).arg(latest());
    try {
        upgrade(connection, version, latest());
    } catch (const StoreError &error) {
        throw StoreError(error.kind(), step + QStringLiteral(" failed, the database is unchanged: ") + error.message());
    }
    transaction.commit();
    return version;
}

} // namespace musb::store
