#include "homesource.h"

#include "planner/learnedbehaviour.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#ifdef MUSB_HAVE_STORE
#include "store/store.h"
#include "store/storeerror.h"
#endif

namespace musb::ui {

QString HomeSource::defaultDatabasePath()
{
#ifdef MUSB_HAVE_STORE
    return store::Location::defaultSqlite().display();
#else
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("musb.sqlite"));
#endif
}

QString HomeSource::defaultHomeFile()
{
    const QString name = QStringLiteral("default-home.json");
    for (const QString &dir : {QStringLiteral(MUSB_SOURCE_FLOORPLANS), QStringLiteral(MUSB_INSTALL_FLOORPLANS),
                               QCoreApplication::applicationDirPath() + QStringLiteral("/../share/musb-studio/floorplans")}) {
        const QFileInfo file(QDir(dir).filePath(name));
        if (file.isFile())
            return file.absoluteFilePath();
    }
    return {};
}

#ifdef MUSB_HAVE_STORE
namespace {
/// The home loaded from the default database: its stored name and row version, for the save,
/// and its L_l, read with the home so that the database is opened once.
struct Opened
{
    QString name;
    qint64 version = 0;
    std::shared_ptr<const LearnedBehaviour> learned;
};
Opened &opened()
{
    static Opened o;
    return o;
}

/// Keeps name, version and L_l of the home just loaded from db.
void remember(const store::Store &db, const QString &name, const store::StoredHome &home)
{
    opened().name = name;
    opened().version = home.version;
    try {
        opened().learned = std::make_shared<const LearnedBehaviour>(db.learnedBehaviour(name, home.document.home));
    } catch (const store::StoreError &) {
        opened().learned = nullptr; // the preview then plans with uniform L_l, as a home file does
    }
}
} // namespace

std::optional<doc::HomeDocument> HomeSource::loadDefaultDatabase(QString *error)
{
    try {
        const auto db = store::Store::openDefault(defaultHomeFile());
        const auto homes = db->homes();
        if (homes.empty()) {
            if (error)
                *error = QCoreApplication::translate("musb::ui::HomeSource", "The database %1 holds no home yet.").arg(db->display());
            return std::nullopt;
        }
        store::StoredHome home = db->loadHome(homes.front().name);
        remember(*db, homes.front().name, home);
        return std::move(home.document);
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return std::nullopt;
    }
}

std::shared_ptr<const LearnedBehaviour> HomeSource::learnedForOpened(const Home &home)
{
    // Read with the home; null (uniform L_l) if it was not, or if the floor no longer matches.
    const auto &learned = opened().learned;
    return learned && learned->regionCount() == static_cast<int>(home.regions.size()) ? learned : nullptr;
}

std::optional<doc::HomeDocument> HomeSource::reloadFromDefaultDatabase(QString *error)
{
    try {
        const auto db = store::Store::openDefault(defaultHomeFile());
        store::StoredHome home = db->loadHome(opened().name);
        remember(*db, opened().name, home);
        return std::move(home.document);
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return std::nullopt;
    }
}

bool HomeSource::saveToDefaultDatabase(const doc::HomeDocument &document, QString *error, bool *conflict)
{
    if (conflict)
        *conflict = false;
    try {
        const auto db = store::Store::openDefault(defaultHomeFile());
        // One transaction inside the store: the whole home or nothing.
        opened().version = db->saveHome(opened().name, document, opened().version);
        opened().name = QString::fromStdString(document.home.name);
        return true;
    } catch (const store::ConflictError &e) {
        if (conflict)
            *conflict = true;
        if (error)
            *error = QCoreApplication::translate("musb::ui::HomeSource", "%1 saved this home on %2 since you opened it.")
                         .arg(e.changedBy(), QLocale().toString(e.changedAt(), QLocale::ShortFormat));
        return false;
    } catch (const store::StoreError &e) {
        if (error)
            *error = e.message();
        return false;
    }
}
#else
std::optional<doc::HomeDocument> HomeSource::loadDefaultDatabase(QString *error)
{
    if (error)
        *error = QCoreApplication::translate("musb::ui::HomeSource", "This build has no database support; opened the default home file.");
    return std::nullopt;
}

std::optional<doc::HomeDocument> HomeSource::reloadFromDefaultDatabase(QString *error)
{
    return loadDefaultDatabase(error);
}

std::shared_ptr<const LearnedBehaviour> HomeSource::learnedForOpened(const Home &)
{
    return nullptr;
}

bool HomeSource::saveToDefaultDatabase(const doc::HomeDocument &, QString *error, bool *conflict)
{
    if (conflict)
        *conflict = false;
    if (error)
        *error = QCoreApplication::translate("musb::ui::HomeSource", "This build has no database support.");
    return false;
}
#endif

} // namespace musb::ui
