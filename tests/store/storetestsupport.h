#pragma once
// What the store's tests share: a throwaway PostgreSQL database per test run, homes built in code,
// and a comparison of two home documents.

#include <QTemporaryDir>
#include "document/homedocument.h"
#include "model/home.h"

#include <QCryptographicHash>
#include <QDate>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcessEnvironment>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStringList>
#include <QTest>
#include <QUrl>

#include <cstdio>

/// In a test function of a backend row: a fresh database, or the row skipped (no PostgreSQL
/// configured) or failed (MUSB_TEST_PG_URL set, but the server cannot be reached or refuses the
/// login). The test class provides QString freshDatabase(QString *skipReason), as StoreTest does.
#define STORETEST_DATABASE(db)                                                                     \
    QString db##SkipReason;                                                                        \
    const QString db = freshDatabase(&db##SkipReason);                                             \
    if (db.isEmpty()) {                                                                            \
        if (storetest::PgServer::configured())                                                     \
            QFAIL(qPrintable(db##SkipReason));                                                     \
        QSKIP(qPrintable(QStringLiteral("PostgreSQL test skipped: ") + db##SkipReason));           \
    }

/// In a test that needs the PostgreSQL server pg: skipped when none is configured, failed with
/// the reason when MUSB_TEST_PG_URL names one that cannot be reached or refuses the login.
#define STORETEST_REQUIRE_POSTGRES(pg)                                                             \
    do {                                                                                           \
        const QString pgWhy = (pg).unavailable();                                                  \
        if (!pgWhy.isEmpty()) {                                                                    \
            if (storetest::PgServer::configured())                                                 \
                QFAIL(qPrintable(pgWhy));                                                          \
            QSKIP(qPrintable(QStringLiteral("PostgreSQL test skipped: ") + pgWhy));                \
        }                                                                                          \
    } while (false)

/// A test of no backend in particular (files, URLs): it runs in the SQLite half.
#define STORETEST_SQLITE_HALF()                                                                    \
    if (!storetest::backends().contains(QStringLiteral("sqlite")))                                 \
    QSKIP("runs with the SQLite half of this test")

/// A test that needs PostgreSQL and nothing else: it runs in the PostgreSQL half.
#define STORETEST_POSTGRES_HALF()                                                                  \
    if (!storetest::backends().contains(QStringLiteral("postgresql")))                             \
    QSKIP("runs with the PostgreSQL half of this test")

/// The test object's main, as QTEST_GUILESS_MAIN, but for the PostgreSQL half exit code 77
/// (skipped) when no server is configured, and 1 (failed, with the reason) when MUSB_TEST_PG_URL
/// is set but the server cannot be reached or refuses the login.
#define STORETEST_MAIN(TestObject)                                                                 \
    int main(int argc, char *argv[])                                                               \
    {                                                                                              \
        QCoreApplication app(argc, argv);                                                          \
        if (storetest::backends() == QStringList{QStringLiteral("postgresql")}) {                  \
            const QString why = storetest::PgServer().unavailable();                               \
            if (!why.isEmpty() && storetest::PgServer::configured()) {                             \
                std::fprintf(stderr, "FAIL: the PostgreSQL tests: %s\n", qPrintable(why));         \
                return 1;                                                                          \
            }                                                                                      \
            if (!why.isEmpty()) {                                                                  \
                std::fprintf(stderr, "SKIP: the PostgreSQL tests: %s\n", qPrintable(why));         \
                return 77;                                                                         \
            }                                                                                      \
        }                                                                                          \
        TestObject test;                                                                           \
        QTEST_SET_MAIN_SOURCE_PATH                                                                 \
        return QTest::qExec(&test, argc, argv);                                                    \
    }

namespace storetest {

using namespace musb;

/// The backends this run tests: MUSB_STORE_BACKEND=sqlite or postgresql, both if unset. CMake
/// registers each store test twice, once per backend, so that ctest reports the PostgreSQL half
/// as skipped (exit code 77) when there is no server, never as passed.
inline QStringList backends()
{
    const QString only = qEnvironmentVariable("MUSB_STORE_BACKEND");
    return only.isEmpty() ? QStringList{QStringLiteral("sqlite"), QStringLiteral("postgresql")} : QStringList{only};
}

/// The backends a data-driven test runs on.
inline void addBackendRows()
{
    QTest::addColumn<QString>("backend");
    for (const QString &backend : backends())
        QTest::newRow(qPrintable(backend)) << backend;
}

/// A database of its own on the server of MUSB_TEST_PG_URL (created on demand, dropped at the end),
/// so that tests running at the same time never see each other's rows.
class PgServer final
{
public:
    ~PgServer()
    {
        for (const QString &name : m_created)
            admin([&](QSqlQuery &q) { q.exec(QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(name)); });
        QSqlDatabase::removeDatabase(QStringLiteral("storetest-admin"));
    }

    /// Whether a server is configured (MUSB_TEST_PG_URL set): then its tests must run, and one
    /// that cannot be reached or refuses the login fails them.
    static bool configured() { return !qEnvironmentVariableIsEmpty("MUSB_TEST_PG_URL"); }

    /// Why PostgreSQL tests cannot run here; empty when they can.
    QString unavailable()
    {
        if (m_url.isEmpty())
            return QStringLiteral("MUSB_TEST_PG_URL is not set (source .ci/postgres; musb_pg_start)");
        QString why;
        admin([&](QSqlQuery &) {}, &why);
        return why;
    }

    /// The URL of a fresh, empty database.
    QString freshDatabase()
    {
        const QString name = QStringLiteral("musb_test_%1_%2").arg(QCoreApplication::applicationPid()).arg(m_created.size());
        QString why;
        admin([&](QSqlQuery &q) {
            if (!q.exec(QStringLiteral("CREATE DATABASE %1").arg(name)))
                why = q.lastError().text();
        }, &why);
        if (!why.isEmpty())
            qFatal("cannot create a test database: %s", qPrintable(why));
        m_created << name;
        QUrl url(m_url);
        url.setPath(u'/' + name);
        return url.toString();
    }

    QString baseUrl() const { return m_url; }

private:
    template<typename F>
    void admin(F &&work, QString *why = nullptr)
    {
        const QUrl url(m_url);
        {
            QSqlDatabase db = QSqlDatabase::contains(QStringLiteral("storetest-admin"))
                                  ? QSqlDatabase::database(QStringLiteral("storetest-admin"), false)
                                  : QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("storetest-admin"));
            db.setHostName(url.host());
            db.setPort(url.port(5432));
            db.setUserName(url.userName());
            db.setPassword(url.password());
            db.setDatabaseName(url.path().mid(1));
            db.setConnectOptions(QStringLiteral("connect_timeout=3"));
            if (!db.isOpen() && !db.open()) {
                if (why)
                    *why = QStringLiteral("MUSB_TEST_PG_URL names PostgreSQL at %1:%2 (user %3), which cannot be "
                                          "reached or refuses the login: %4")
                               .arg(url.host()).arg(url.port(5432)).arg(url.userName(), db.lastError().text().trimmed());
                return;
            }
            QSqlQuery q(db);
            work(q);
        }
    }

    QString m_url = qEnvironmentVariable("MUSB_TEST_PG_URL");
    QStringList m_created;
};

/// A fresh, empty database of a data row's backend: a new SQLite file in dir, or a new database
/// on the test server; empty with *skipReason set when the row needs PostgreSQL and there is none
/// (STORETEST_DATABASE then skips, or fails where a server is configured).
inline QString freshDatabase(const QString &backend, const QTemporaryDir &dir, int &count, PgServer &pg,
                             QString *skipReason)
{
    if (backend == u"sqlite")
        return dir.filePath(QStringLiteral("db%1.sqlite").arg(++count));
    const QString why = pg.unavailable();
    if (!why.isEmpty()) {
        *skipReason = why;
        return {};
    }
    return pg.freshDatabase();
}

/// The base of a store test object: the folder of its SQLite files, the PostgreSQL server, and
/// the freshDatabase() that STORETEST_DATABASE calls (the row's "backend" column says which).
class StoreTest : public QObject
{
protected:
    QString freshDatabase(QString *skipReason)
    {
        QFETCH(QString, backend);
        return storetest::freshDatabase(backend, m_dir, m_count, m_pg, skipReason);
    }

    QTemporaryDir m_dir;
    PgServer m_pg;
    int m_count = 0;
};

/// A rectangle region, counter-clockwise and closed as the loader normalises them.
inline Region rectangle(const std::string &id, const std::string &cls, double x0, double y0, double x1, double y1)
{
    Region r;
    r.id = id;
    r.name = "Room " + id;
    r.classId = cls;
    for (const Point &p : {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1), Point(x0, y0)})
        r.polygon.outer().push_back(p);
    return r;
}

/// A valid home of a corridor with `rooms` private rooms on one side, a common room at the end,
/// one resident per room with a schedule; optional members and unknown members everywhere.
inline doc::HomeDocument corridorHome(const std::string &name, int rooms)
{
    doc::HomeDocument d;
    Home &h = d.home;
    h.name = name;
    h.classes = {{"common", "Common room", 0.35, false, "#ffcc00"},
                 {"corridor", "Corridor", 0.05, false, ""},
                 {"private", "Private room", 0.2, true, "#88aaff"}};
    h.ownRoomWeight = 0.4;
    h.robotStartRegion = "lounge";
    h.params.dt = 15;
    h.params.alpha = 0.2;
    h.params.cooldown = 3;
    h.params.hDrives = false;
    h.params.searchDetectProb = 0.85;
    h.params.dwellMinutes = 15;
    h.params.robotSpeed = 0.55;
    const double width = 4;
    h.regions.push_back(rectangle("corridor", "corridor", 0, 0, width * rooms, 2.5));
    h.regions.push_back(rectangle("lounge", "common", width * rooms, 0, width * rooms + 8, 7.5));
    h.regions.back().robotQuiet = {{0, 6 * 3600.0}, {22 * 3600.0, 24 * 3600.0}};
    h.doorways.push_back({"door-lounge", {"corridor", "lounge"}, Point(width * rooms, 0.5), Point(width * rooms, 2), false});
    for (int i = 0; i < rooms; ++i) {
        const std::string room = "p" + std::to_string(i + 1);
        h.regions.push_back(rectangle(room, "private", width * i, 2.5, width * (i + 1), 7.5));
        h.doorways.push_back({"door-" + room, {"corridor", room}, Point(width * i + 1, 2.5), Point(width * i + 1.9, 2.5), i % 7 == 3});
        Resident r;
        r.id = "r" + std::to_string(i + 1);
        r.name = "Resident " + std::to_string(i + 1) + " (née Ünal)";
        r.room = room;
        r.speed = 0.1 + 0.001 * i;
        r.schedule.push_back({8 * 3600.0, 9 * 3600.0, "lounge", true, "Breakfast", {}, std::nullopt});
        r.schedule.push_back({10 * 3600.0 + 30, 10 * 3600.0 + 1800.5, room, false, "Nurse visit",
                              {Weekday::Mon, Weekday::Thu}, std::nullopt});
        r.schedule.push_back({15 * 3600.0, 16 * 3600.0, "lounge", true, "Bingo", {}, Date{2024, 5, 17}});
        if (i % 5 == 0)
            r.absent.push_back({Date{2024, 6, 1}, Date{2024, 6, 14}, "Holiday"});
        h.residents.push_back(std::move(r));
    }
    return d;
}

/// Unknown members at every level the file format has.
inline void addUnknownMembers(doc::HomeDocument &d)
{
    d.extraTop.insert(QStringLiteral("bbox"), QJsonArray{0, 0, 10, 10});
    d.extraMusb.insert(QStringLiteral("architect"), QStringLiteral("Ödön & Co"));
    d.extraRobot.insert(QStringLiteral("model"), QStringLiteral("TIAGo"));
    d.extraParameters.insert(QStringLiteral("future_knob"), 3.25);
    d.extraFeature.insert(QStringLiteral("lounge"), {{QStringLiteral("bbox"), QJsonArray{1, 2, 3, 4}}});
    d.extraFeatureProperties.insert(QStringLiteral("lounge"), {{QStringLiteral("carpet"), true}});
    d.extraFeatureProperties.insert(QStringLiteral("door-p1"), {{QStringLiteral("width_label"), QStringLiteral("90 cm")}});
    d.extraGeometry.insert(QStringLiteral("corridor"), {{QStringLiteral("crs"), QStringLiteral("map")}});
    d.extraQuiet.insert(QStringLiteral("lounge#1"), {{QStringLiteral("why"), QStringLiteral("night")}});
    d.extraClass.insert(QStringLiteral("private"), {{QStringLiteral("icon"), QStringLiteral("bed")}});
    d.extraResident.insert(QStringLiteral("r1"), {{QStringLiteral("diet"), QJsonObject{{QStringLiteral("salt"), false}}}});
    d.extraScheduleItem.insert(QStringLiteral("r1#2"), {{QStringLiteral("organiser"), QStringLiteral("Anna")}});
    d.extraAbsence.insert(QStringLiteral("r1#0"), {{QStringLiteral("contact"), QStringLiteral("+41 00")}});
    // Keys whose owner is not in the home are kept too.
    d.extraResident.insert(QStringLiteral("r-gone"), {{QStringLiteral("note"), QStringLiteral("moved out")}});
    d.mapPath = QStringLiteral("maps/floor.yaml");
}

// ---- comparing models --------------------------------------------------------------------------

/// The first difference between two documents ("" if none), named so that a failure says where.
inline QString difference(const doc::HomeDocument &x, const doc::HomeDocument &y)
{
    return doc::documentDifference(x, y).value_or(QString());
}

inline Date dateOf(const QDate &d)
{
    return Date{d.year(), d.month(), d.day()};
}

/// The bytes of a file, hashed: "nothing overwritten" means the hash did not change.
inline QByteArray fileHash(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256).toHex();
}

} // namespace storetest
