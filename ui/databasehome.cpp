#include "databasehome.h"

#include "document/homelocation.h"
#include "planning/learnedbehaviour.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QCoreApplication>
#include <QLocale>

namespace musb::ui {

DatabaseHome::~DatabaseHome() = default;

std::unique_ptr<DatabaseHome> DatabaseHome::connect(const QString &location, const QString &password, QString *error)
{
    try {
        store::Location where = store::Location::parse(location.trimmed());
        if (!password.isEmpty())
            where.password = password;
        std::unique_ptr<DatabaseHome> home(new DatabaseHome);
        home->m_store = std::make_shared<store::Store>(where);
        return home;
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return nullptr;
    }
}

std::unique_ptr<DatabaseHome> DatabaseHome::connectDefault(QString *error)
{
    try {
        std::unique_ptr<DatabaseHome> home(new DatabaseHome);
        home->m_store = store::Store::openDefault(doc::defaultHomeFile());
        return home;
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return nullptr;
    }
}

QString DatabaseHome::display() const { return m_store->display(); }

QStringList DatabaseHome::homes() const
{
    QStringList names;
    try {
        for (const store::HomeSummary &h : m_store->homes())
            names << h.name;
    } catch (const store::StoreError &) {
    }
    return names;
}

std::optional<doc::HomeDocument> DatabaseHome::load(const QString &name, QString *error)
{
    try {
        store::StoredHome stored = m_store->loadHome(name);
        m_name = name;
        m_version = stored.version;
        try {
            m_learned = std::make_shared<const LearnedBehaviour>(m_store->learnedBehaviour(name, stored.document.home));
        } catch (const store::StoreError &) {
            m_learned = nullptr; // uniform L_l, as a home file plans
        }
        return std::move(stored.document);
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return std::nullopt;
    }
}

std::optional<doc::HomeDocument> DatabaseHome::reload(QString *error)
{
    return load(m_name, error);
}

DatabaseHome::Saved DatabaseHome::save(const doc::HomeDocument &document, QString *error)
{
    try {
        m_version = m_store->saveHome(m_name, document, m_version);
        m_name = QString::fromStdString(document.home.name);
        return Saved::Yes;
    } catch (const store::ConflictError &e) {
        if (error)
            *error = tr("%1 saved this home on %2 since you opened it.")
                         .arg(e.changedBy(), QLocale().toString(e.changedAt(), QLocale::ShortFormat));
        return Saved::Conflict;
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return Saved::Failed;
    }
}

bool DatabaseHome::saveCopy(doc::HomeDocument document, QString *copyName, QString *error)
{
    try {
        const QStringList taken = homes();
        const QString base = QString::fromStdString(document.home.name);
        QString name;
        for (int n = 1; name.isEmpty() || taken.contains(name); ++n)
            name = n == 1 ? tr("%1 (copy)").arg(base) : tr("%1 (copy %2)").arg(base).arg(n);
        document.home.name = name.toStdString();
        m_version = m_store->importHome(document);
        m_name = name;
        if (copyName)
            *copyName = name;
        return true;
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return false;
    }
}

std::shared_ptr<const LearnedBehaviour> DatabaseHome::learned(const Home &home) const
{
    return m_learned && m_learned->covers(home) ? m_learned : nullptr;
}

} // namespace musb::ui
