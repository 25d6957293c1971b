#include "homeloader.h"

#include "location.h"
#include "storeerror.h"

#include "document/homefile.h"
#include "planning/learnedbehaviour.h"

namespace musb::store {

HomeRead HomeLoader::readFile(const QString &path)
{
    doc::LoadResult file = doc::loadHomeFile(path);
    HomeRead read;
    read.issues = std::move(file.issues);
    if (!file.document)
        return read;
    // Validation goes on over a home with parse faults: it reports what the parser could not.
    for (Issue &issue : doc::checkHome(*file.document))
        read.issues.push_back(std::move(issue));
    read.home = LoadedHome{std::move(*file.document), doc::HomeLocation::file(path), {}, nullptr, {}};
    return read;
}

std::unique_ptr<Store> HomeLoader::open(const QString &db, const OpenOptions &options)
{
    if (db.isEmpty())
        return Store::openDefault(doc::defaultHomeFile(), options);
    return std::make_unique<Store>(db, options);
}

HomeRead HomeLoader::readDatabase(const QString &db, const QString &name, const std::optional<Date> &detectionsOf,
                                  const OpenOptions &options)
{
    HomeRead read;
    try {
        const std::unique_ptr<Store> store = open(db, options);
        QString stored = name;
        if (stored.isEmpty()) {
            const std::vector<HomeSummary> homes = store->homes();
            if (homes.empty()) {
                read.issues.push_back(Issue::error({}, "the database " + store->display().toStdString()
                                                           + " holds no home yet"));
                return read;
            }
            stored = homes.front().name;
        }
        StoredHome home = store->loadHome(stored);
        read.issues = doc::checkHome(home.document);
        LoadedHome loaded{std::move(home.document), doc::HomeLocation::database(db, stored, home.version),
                          detectionsOf ? store->detections(stored, *detectionsOf) : std::vector<Detection>(),
                          nullptr, {}};
        read.home = std::move(loaded);
        // L_l is laid out over the floor's regions: only for a valid home.
        if (!hasErrors(read.issues))
            read.home->learned = std::make_shared<const LearnedBehaviour>(store->learnedBehaviour(stored, read.home->home()));
    } catch (const StoreError &error) {
        read.issues.push_back(Issue::error({}, error.message().toStdString()));
    }
    return read;
}

HomeRead HomeLoader::read(const doc::HomeLocation &location, const std::optional<Date> &detectionsOf,
                          const OpenOptions &options)
{
    switch (location.kind) {
    case doc::HomeLocation::Kind::File:
        return readFile(location.path);
    case doc::HomeLocation::Kind::Database:
        return readDatabase(location.path, location.homeName, detectionsOf, options);
    case doc::HomeLocation::Kind::None:
        break;
    }
    HomeRead nothing;
    nothing.issues.push_back(Issue::error({}, "the home has not been saved anywhere yet"));
    return nothing;
}

doc::HomeLocation HomeLoader::saveToDatabase(const doc::HomeDocument &document, const doc::HomeLocation &location)
{
    const std::unique_ptr<Store> store = open(location.path, {});
    // One transaction inside the store: the whole home or nothing.
    const qint64 version = store->saveHome(location.homeName, document, location.version);
    return doc::HomeLocation::database(location.path, QString::fromStdString(document.home.name), version);
}

QString HomeLoader::defaultDatabase()
{
    return Location::defaultSqlite().display();
}

} // namespace musb::store
