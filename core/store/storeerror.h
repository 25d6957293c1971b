#pragma once
// The store's exceptions: every fault of a database, with a message a care-home engineer can act on.

#include <QDateTime>
#include <QString>

#include <stdexcept>

namespace musb::store {

/// A database fault (cannot open, damaged, newer schema, unknown home, …) with one clear message.
class StoreError : public std::runtime_error
{
public:
    enum class Kind {
        Unavailable, ///< cannot open or connect (missing file, wrong password, server down)
        Damaged,     ///< not a readable M-USB Studio database (corrupt, truncated, foreign)
        Newer,       ///< written by a newer version of the program; left untouched
        NotFound,    ///< no such home
        Exists,      ///< a home of that name exists (import without replace)
        Conflict,    ///< someone else saved the home since it was loaded
        Invalid,     ///< the data given does not hold (unknown resident, bad time, …)
        Failed,      ///< a query failed
    };

    StoreError(Kind kind, const QString &message)
        : std::runtime_error(message.toStdString()), m_kind(kind), m_message(message)
    {}
    Kind kind() const { return m_kind; }
    const QString &message() const { return m_message; }

private:
    Kind m_kind;
    QString m_message;
};

/// A save refused because the stored home is newer than the copy it was based on (shared use).
class ConflictError final : public StoreError
{
public:
    ConflictError(const QString &message, qint64 storedVersion, QString changedBy, QDateTime changedAt)
        : StoreError(Kind::Conflict, message)
        , m_storedVersion(storedVersion)
        , m_changedBy(std::move(changedBy))
        , m_changedAt(std::move(changedAt))
    {}
    qint64 storedVersion() const { return m_storedVersion; }
    const QString &changedBy() const { return m_changedBy; } ///< "user@host"
    const QDateTime &changedAt() const { return m_changedAt; }

private:
    qint64 m_storedVersion;
    QString m_changedBy;
    QDateTime m_changedAt;
};

} // namespace musb::store
