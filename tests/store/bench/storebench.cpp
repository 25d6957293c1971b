// store_bench [--runs N]: the store's timings on the default home, SQLite and (with
// MUSB_TEST_PG_URL) PostgreSQL — the median and the worst of N runs.
//   import: a fresh database, importHome of the default home (one transaction);
//   open + load for planning: Store(db) for reading, as `musb plan --db` does, loadHome, the day's
//   detections and L_l, on a database with 30 days of detections learned for every resident;
//   open for writing: the same open with the scan of the whole file for damage and the purge.

#include "storetestsupport.h"

#include "document/homefile.h"
#include "planning/learnedbehaviour.h"
#include "store/store.h"

#include <QCoreApplication>
#include <QDate>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdio>
#include <functional>

using namespace musb;
using namespace musb::store;

namespace {

struct Figures final
{
    double median = 0;
    double worst = 0;
};

Figures measure(int runs, const std::function<void(int)> &prepare, const std::function<void(int)> &work)
{
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        prepare(i);
        QElapsedTimer timer;
        timer.start();
        work(i);
        ms.push_back(double(timer.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.back()};
}

/// 30 days of detections (every resident, every 20 minutes from 08:00 to 20:00), each day learned.
void fillHistory(const QString &db, const doc::HomeDocument &home)
{
    Store store(db);
    const QString name = QString::fromStdString(home.home.name);
    QRandomGenerator random(7);
    for (int day = 30; day >= 0; --day) {
        const QDate d = QDate::currentDate().addDays(-day);
        const Date date{d.year(), d.month(), d.day()};
        std::vector<Detection> detections;
        for (const Resident &r : home.home.residents)
            for (Seconds t = 8 * 3600; t < 20 * 3600; t += 1200)
                detections.push_back({r.id, home.home.regions[random.bounded(int(home.home.regions.size()))].id, t});
        store.addDetections(name, date, detections);
        if (day > 0)
            store.learn(name, date);
    }
}

void report(const char *what, const Figures &f, double budget)
{
    std::printf("  %-44s median %7.2f ms   worst %7.2f ms   (target ≤ %.0f ms)\n", what, f.median, f.worst, budget);
}

void benchBackend(const char *label, const std::function<QString()> &fresh, int runs, const doc::HomeDocument &home)
{
    std::printf("%s\n", label);
    std::vector<QString> dbs(static_cast<size_t>(runs));
    const Figures import = measure(
        runs, [&](int i) { dbs[size_t(i)] = fresh(); Store(dbs[size_t(i)], OpenOptions{true, {}, true}); },
        [&](int i) {
            Store store(dbs[size_t(i)]);
            store.importHome(home);
        });
    report("import the default home (open + import)", import, 200);

    const QString db = dbs.front();
    fillHistory(db, home);
    const QString name = QString::fromStdString(home.home.name);
    const QDate d = QDate::currentDate();
    const Date today{d.year(), d.month(), d.day()};
    size_t detections = 0;
    OpenOptions forPlanning; // as `musb plan --db` opens it
    forPlanning.readOnly = true;
    const Figures load = measure(runs, [](int) {}, [&](int) {
        Store store(db, forPlanning);
        const StoredHome stored = store.loadHome(name);
        detections = store.detections(name, today).size();
        const LearnedBehaviour learned = store.learnedBehaviour(name, stored.document.home);
        if (learned.residents().size() != home.home.residents.size())
            qFatal("the learned behaviour did not load");
    });
    report("open + load home, detections, L_l", load, 50);
    // Where the time goes, step by step.
    std::unique_ptr<Store> store;
    StoredHome stored;
    report("  open for reading (header, schema version)", measure(runs, [&](int) { store.reset(); }, [&](int) {
        store = std::make_unique<Store>(db, forPlanning);
    }), 50);
    report("  loadHome", measure(runs, [](int) {}, [&](int) { stored = store->loadHome(name); }), 50);
    report("  the day's detections", measure(runs, [](int) {}, [&](int) { store->detections(name, today); }), 50);
    report("  L_l", measure(runs, [](int) {}, [&](int) { store->learnedBehaviour(name, stored.document.home); }), 50);
    std::printf("  (%zu detections today, L_l learned for %zu residents over 30 days)\n", detections,
                home.home.residents.size());
    store.reset();
    report("open for writing (+ quick_check, purge)", measure(runs, [&](int) { store.reset(); }, [&](int) {
        store = std::make_unique<Store>(db);
    }), 50);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const int runs = std::max(3, app.arguments().indexOf(QStringLiteral("--runs")) > 0
                                     ? app.arguments().value(app.arguments().indexOf(QStringLiteral("--runs")) + 1).toInt()
                                     : 15);
    const doc::LoadResult file = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!file.ok())
        qFatal("the default home does not load");
    const doc::HomeDocument &home = *file.document;
    std::printf("store_bench: the default home (%zu regions, %zu doorways, %zu residents), %d runs each\n",
                home.home.regions.size(), home.home.doorways.size(), home.home.residents.size(), runs);

    QTemporaryDir dir;
    int count = 0;
    benchBackend("SQLite (a file in a temporary folder)",
                 [&] { return dir.filePath(QStringLiteral("bench%1.sqlite").arg(++count)); }, runs, home);

    storetest::PgServer pg;
    const QString why = pg.unavailable();
    if (why.isEmpty())
        benchBackend("PostgreSQL (loopback)", [&] { return pg.freshDatabase(); }, runs, home);
    else
        std::printf("PostgreSQL: not measured (%s)\n", qPrintable(why));
    return 0;
}
