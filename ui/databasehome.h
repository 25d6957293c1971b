#pragma once
// A home opened with File → Open from database…: a SQLite file or a PostgreSQL server that
// several workstations share. The store stays open, so a password is used once, to connect, and
// kept nowhere else; saves carry the row version so that a stale save is refused (SPEC §8).

#include "document/homedocument.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace musb {
class LearnedBehaviour;
}
namespace musb::store {
class Store;
}

namespace musb::ui {

/// One connection to a chosen database and the home loaded from it.
class DatabaseHome final
{
    Q_DECLARE_TR_FUNCTIONS(DatabaseHome)
public:
    ~DatabaseHome();
    /// location: a file path or a postgresql:// URL; password (may be empty) overrides the URL's
    /// and PGPASSWORD. Null and *error when it cannot be opened.
    static std::unique_ptr<DatabaseHome> connect(const QString &location, const QString &password, QString *error);
    /// The studio's own database (HomeLoader::defaultDatabase()), created and seeded with the
    /// default home on first use.
    static std::unique_ptr<DatabaseHome> connectDefault(QString *error);

    /// The URL or path, without any password (for the title, the settings, messages).
    QString display() const;
    QStringList homes() const;
    /// Loads a home by name; it becomes the one save() writes.
    std::optional<doc::HomeDocument> load(const QString &name, QString *error);
    /// The loaded home as stored now (after a refused save).
    std::optional<doc::HomeDocument> reload(QString *error);
    enum class Saved { Yes, Conflict, Failed };
    /// One transaction; Conflict (and *error saying who and when) if someone saved it since.
    Saved save(const doc::HomeDocument &document, QString *error);
    /// Stores the document as a new home "<name> (copy N)" and makes it the opened one.
    bool saveCopy(doc::HomeDocument document, QString *copyName, QString *error);
    /// L_l read with the home (null: none, or no longer matching its regions).
    std::shared_ptr<const LearnedBehaviour> learned(const Home &home) const;
    const QString &homeName() const { return m_name; }
    /// The loaded home's row version (SPEC §8).
    qint64 version() const { return m_version; }
    /// The open database, shared with whoever keeps data for the home (the robot's search).
    const std::shared_ptr<store::Store> &store() const { return m_store; }

private:
    DatabaseHome() = default;

    std::shared_ptr<store::Store> m_store;
    QString m_name;
    qint64 m_version = 0;
    std::shared_ptr<const LearnedBehaviour> m_learned;
};

} // namespace musb::ui
