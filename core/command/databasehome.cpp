// The `musb` command's `--db DB --home NAME` (SPEC §8, §10): the home, the detections of the
// query's date and the learned behaviour, read from the care home's database.

#include "context.h"

#include "document/homefile.h"
#include "planner/learnedbehaviour.h"
#include "store/store.h"
#include "store/storeerror.h"

namespace musb::command {

HomeSource readDatabaseHome(const QString &db, const QString &name, const Date &date)
{
    HomeSource source;
    try {
        store::OpenOptions options;
        options.readOnly = true; // planning reads: no scan of the whole file, no purge
        store::Store store(db, options);
        store::StoredHome stored = store.loadHome(name);
        source.issues = doc::checkHome(stored.document);
        LoadedHome loaded{std::move(stored.document), store.display(), store.detections(name, date), nullptr, {}};
        if (!hasErrors(source.issues)) // L_l is laid out over the floor's regions: only for a valid one
            loaded.learned = std::make_shared<const LearnedBehaviour>(store.learnedBehaviour(name, loaded.home()));
        source.home = std::move(loaded);
    } catch (const store::StoreError &error) {
        source.issues.push_back(Issue::error({}, error.message().toStdString()));
    }
    return source;
}

} // namespace musb::command
