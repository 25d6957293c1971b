#include "connection.h"

#include "storeerror.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QtEndian>

#include <atomic>

namespace musb::store {

namespace {

constexpr int kBusyTimeoutMs = 10000; ///< how long a writer waits for another one (SQLite)
constexpr int kConnectTimeoutS = 5;   ///< how long to wait for an unreachable server

QString uniqueConnectionName()
{
    static std::atomic<quint64> counter{0};
    return QStringLiteral("musb-store-%1").arg(++counter);
}

/// Why an existing file cannot be an SQLite database, from its 100-byte header; empty if it can.
/// Checked before SQLite opens it, so that a damaged file is reported and never written to.
QString sqliteHeaderFault(const QString &path, qint64 size)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot be read: %1").arg(file.errorString());
    const QByteArray header = file.read(100);
    if (header.size() < 100 || !header.startsWith(QByteArrayLiteral("SQLite format 3\0")))
        return QStringLiteral("is not an SQLite database (or its beginning is damaged)");
    const auto *bytes = reinterpret_cast<const uchar *>(header.constData());
    quint32 pageSize = qFromBigEndian<quint16>(bytes + 16);
    if (pageSize == 1)
        pageSize = 65536;
    if (pageSize < 512 || (pageSize & (pageSize - 1)) != 0)
        return QStringLiteral("has a damaged header (page size %1)").arg(pageSize);
    // The page count at offset 28 is valid when offset 92 matches the change counter at 24.
    const quint32 pages = qFromBigEndian<quint32>(bytes + 28);
    const bool countValid = qFromBigEndian<quint32>(bytes + 92) == qFromBigEndian<quint32>(bytes + 24);
    if (size % pageSize != 0 || (countValid && size < qint64(pages) * pageSize))
        return QStringLiteral("is truncated: %1 bytes, but its header describes %2")
            .arg(size)
            .arg(qint64(pages) * pageSize);
    return {};
}

bool isSqliteDamage(const QSqlError &error)
{
    const int code = error.nativeErrorCode().toInt() & 0xff;
    return code == 11 /* SQLITE_CORRUPT */ || code == 26 /* SQLITE_NOTADB */;
}

QString oneLine(const QString &text)
{
    return text.simplified();
}

} // namespace

Connection::Connection(const Location &location, bool create)
    : m_location(location)
    , m_name(uniqueConnectionName())
{
    const QString driver = isSqlite() ? QStringLiteral("QSQLITE") : QStringLiteral("QPSQL");
    m_db = QSqlDatabase::addDatabase(driver, m_name);
    if (!m_db.isValid())
        throw StoreError(StoreError::Kind::Unavailable,
                         QStringLiteral("the Qt SQL driver %1 is not available (Debian package %2)")
                             .arg(driver, isSqlite() ? QStringLiteral("libqt6sql6-sqlite")
                                                     : QStringLiteral("libqt6sql6-psql")));
    if (isSqlite())
        openSqlite(create);
    else
        openPostgres();
}

Connection::~Connection()
{
    m_db.close();
    m_db = QSqlDatabase();
    QSqlDatabase::removeDatabase(m_name);
}

void Connection::openSqlite(bool create)
{
    const QString &path = m_location.path;
    const QFileInfo info(path);
    if (!info.exists()) {
        if (!create)
            throw StoreError(StoreError::Kind::Unavailable, QStringLiteral("there is no database at %1").arg(path));
        if (!QDir().mkpath(info.absolutePath()))
            throw StoreError(StoreError::Kind::Unavailable,
                             QStringLiteral("cannot create the folder %1").arg(info.absolutePath()));
    } else if (info.isDir()) {
        throw StoreError(StoreError::Kind::Unavailable, QStringLiteral("%1 is a folder, not a database").arg(path));
    } else if (info.size() == 0 && !create) {
        throw StoreError(StoreError::Kind::Damaged, QStringLiteral("%1 is empty: not an M-USB Studio database").arg(path));
    } else if (info.size() > 0) {
        const QString fault = sqliteHeaderFault(path, info.size());
        if (!fault.isEmpty())
            throw StoreError(StoreError::Kind::Damaged, path + u' ' + fault);
    }
    m_db.setDatabaseName(path);
    m_db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs));
    if (!m_db.open())
        throw StoreError(StoreError::Kind::Unavailable,
                         QStringLiteral("cannot open %1: %2").arg(path, oneLine(m_db.lastError().text())));
    exec(QStringLiteral("PRAGMA foreign_keys = ON"));
    exec(QStringLiteral("PRAGMA cell_size_check = ON")); // damaged pages fail when read, not later
}

void Connection::verify() const
{
    if (!isSqlite())
        return;
    const QString check = scalar(QStringLiteral("PRAGMA quick_check(1)")).toString();
    if (check != u"ok")
        throw StoreError(StoreError::Kind::Damaged, QStringLiteral("%1 is damaged: %2").arg(m_location.path, check));
}

void Connection::openPostgres()
{
    m_db.setHostName(m_location.host);
    m_db.setPort(m_location.port);
    m_db.setDatabaseName(m_location.database);
    m_db.setUserName(m_location.user);
    m_db.setPassword(m_location.password);
    QString options = QStringLiteral("connect_timeout=%1;application_name=musb-studio").arg(kConnectTimeoutS);
    if (!m_location.options.isEmpty())
        options += u';' + m_location.options; // later options win in libpq
    m_db.setConnectOptions(options);
    if (m_db.open())
        return;
    QString why = oneLine(m_db.lastError().databaseText());
    if (why.isEmpty())
        why = oneLine(m_db.lastError().text());
    if (why.contains(u"no password supplied"))
        why += QStringLiteral(" (give it in the URL or in PGPASSWORD)");
    throw StoreError(StoreError::Kind::Unavailable,
                     QStringLiteral("cannot connect to %1: %2").arg(m_location.display(), why));
}

QSqlQuery Connection::prepare(const QString &sql) const
{
    QSqlQuery query(m_db);
    query.setForwardOnly(true);
    if (!query.prepare(sql))
        fail(query.lastError(), sql);
    return query;
}

void Connection::exec(QSqlQuery &query) const
{
    if (!query.exec())
        fail(query.lastError(), query.lastQuery());
}

QSqlQuery Connection::exec(const QString &sql, const QVariantList &values) const
{
    if (values.isEmpty()) {
        // Constant SQL runs directly: PostgreSQL cannot PREPARE BEGIN, DDL or SET.
        QSqlQuery query(m_db);
        query.setForwardOnly(true);
        if (!query.exec(sql))
            fail(query.lastError(), sql);
        return query;
    }
    QSqlQuery query = prepare(sql);
    for (const QVariant &value : values)
        query.addBindValue(value);
    exec(query);
    return query;
}

QVariant Connection::scalar(const QString &sql, const QVariantList &values) const
{
    QSqlQuery query = exec(sql, values);
    return query.next() ? query.value(0) : QVariant();
}

QStringList Connection::tables() const
{
    QSqlQuery query = isSqlite()
        ? exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"))
        : exec(QStringLiteral("SELECT table_name FROM information_schema.tables WHERE table_schema = current_schema()"));
    QStringList names;
    while (query.next())
        names << query.value(0).toString();
    return names;
}

void Connection::enableWal() const
{
    if (isSqlite() && scalar(QStringLiteral("PRAGMA journal_mode = WAL")).toString() != u"wal")
        throw StoreError(StoreError::Kind::Unavailable,
                         QStringLiteral("%1: cannot switch to write-ahead logging").arg(m_location.path));
}

void Connection::fail(const QSqlError &error, const QString &what) const
{
    QString text = oneLine(error.databaseText());
    if (text.isEmpty())
        text = oneLine(error.text());
    if (isSqlite() && isSqliteDamage(error))
        throw StoreError(StoreError::Kind::Damaged, QStringLiteral("%1 is damaged: %2").arg(m_location.path, text));
    throw StoreError(StoreError::Kind::Failed,
                     QStringLiteral("%1: %2 (in: %3)").arg(m_location.display(), text, oneLine(what).left(120)));
}

} // namespace musb::store
