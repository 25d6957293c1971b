#include "location.h"

#include "storeerror.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUrl>
#include <QUrlQuery>

namespace musb::store {

namespace {

// The libpq parameters a URL may carry; anything else is a typo we should not pass on silently.
const QStringList kPgOptions{QStringLiteral("sslmode"),         QStringLiteral("sslrootcert"),
                             QStringLiteral("sslcert"),         QStringLiteral("sslkey"),
                             QStringLiteral("connect_timeout"), QStringLiteral("application_name"),
                             QStringLiteral("target_session_attrs")};

StoreError badUrl(const QString &text, const QString &why)
{
    QUrl url(text);
    url.setPassword({});
    return StoreError(StoreError::Kind::Invalid,
                      QStringLiteral("%1 is not a usable database URL: %2").arg(url.toString(), why));
}

QString pgOptions(const QUrl &url, const QString &text)
{
    QStringList options;
    for (const auto &[key, value] : QUrlQuery(url).queryItems(QUrl::FullyDecoded)) {
        if (!kPgOptions.contains(key))
            throw badUrl(text, QStringLiteral("unknown option \"%1\" (known: %2)").arg(key, kPgOptions.join(u", ")));
        if (value.isEmpty() || value.contains(u' ') || value.contains(u'\'') || value.contains(u';'))
            throw badUrl(text, QStringLiteral("option \"%1\" needs a value without spaces or quotes").arg(key));
        options << key + u'=' + value;
    }
    return options.join(u';');
}

Location parsePostgres(const QString &text)
{
    const QUrl url(text, QUrl::StrictMode);
    if (!url.isValid())
        throw badUrl(text, url.errorString());
    Location location;
    location.backend = Backend::Postgres;
    location.host = url.host(QUrl::FullyDecoded);
    location.port = url.port(5432);
    location.database = url.path(QUrl::FullyDecoded).mid(1);
    location.user = url.userName(QUrl::FullyDecoded);
    location.password = url.password(QUrl::FullyDecoded);
    if (location.password.isEmpty())
        location.password = qEnvironmentVariable("PGPASSWORD");
    location.options = pgOptions(url, text);
    if (location.host.isEmpty())
        throw badUrl(text, QStringLiteral("it names no host"));
    if (location.database.isEmpty() || location.database.contains(u'/'))
        throw badUrl(text, QStringLiteral("it names no database (…/DBNAME)"));
    return location;
}

} // namespace

Location Location::parse(const QString &text)
{
    if (text.trimmed().isEmpty())
        throw StoreError(StoreError::Kind::Invalid, QStringLiteral("no database given"));
    if (text.startsWith(u"postgresql://") || text.startsWith(u"postgres://"))
        return parsePostgres(text);
    const qsizetype scheme = text.indexOf(u"://");
    if (scheme > 0 && !text.left(scheme).contains(u'/'))
        throw StoreError(StoreError::Kind::Invalid,
                         QStringLiteral("%1: unknown kind of database \"%2\" (a file path or a postgresql:// URL)")
                             .arg(text, text.left(scheme)));
    Location location;
    location.path = QFileInfo(text).absoluteFilePath();
    return location;
}

Location Location::defaultSqlite()
{
    // The studio and `musb` share one database: the folder is named after the product, not after
    // the running program (AppDataLocation would give each binary its own).
    const QString data = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    Location location;
    location.path = QDir(data).filePath(QStringLiteral("musb-studio/musb.sqlite"));
    return location;
}

QString Location::display() const
{
    if (backend == Backend::Sqlite)
        return path;
    QString text = QStringLiteral("postgresql://");
    if (!user.isEmpty())
        text += user + u'@';
    text += (host.contains(u':') ? u'[' + host + u']' : host) + u':' + QString::number(port) + u'/' + database;
    return text;
}

} // namespace musb::store
