// Opening a store (SPEC §8): locations, the migration from the shipped version-1 schema, and every
// database that must be refused with a clear message and left untouched.

#include "storetestsupport.h"

#include "document/homefile.h"
#include "planning/learnedbehaviour.h"
#include "store/location.h"
#include "store/schema.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace musb;
using namespace musb::store;

namespace {

/// What opening db with options throws; nothing when the store opens.
std::optional<StoreError> refusal(const QString &db, const OpenOptions &options = {})
{
    try {
        Store store(db, options);
    } catch (const StoreError &e) {
        return e;
    }
    return std::nullopt;
}

/// A plain Qt SQL connection beside the store, to build or inspect a database by hand.
class RawDatabase final
{
public:
    explicit RawDatabase(const QString &db)
    {
        const Location l = Location::parse(db);
        m_db = QSqlDatabase::addDatabase(l.backend == Backend::Sqlite ? QStringLiteral("QSQLITE") : QStringLiteral("QPSQL"), m_name);
        m_db.setDatabaseName(l.backend == Backend::Sqlite ? l.path : l.database);
        m_db.setHostName(l.host);
        m_db.setPort(l.port);
        m_db.setUserName(l.user);
        m_db.setPassword(l.password);
        if (!m_db.open())
            qFatal("raw connection: %s", qPrintable(m_db.lastError().text()));
    }
    ~RawDatabase()
    {
        m_db.close();
        m_db = QSqlDatabase();
        QSqlDatabase::removeDatabase(m_name);
    }
    bool exec(const QString &sql, const QVariantList &values = {})
    {
        QSqlQuery q(m_db);
        if (!values.isEmpty()) { // PostgreSQL cannot PREPARE DDL
            q.prepare(sql);
            for (const QVariant &v : values)
                q.addBindValue(v);
        }
        if (values.isEmpty() ? !q.exec(sql) : !q.exec()) {
            qWarning("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
            return false;
        }
        return true;
    }
    QVariant scalar(const QString &sql)
    {
        QSqlQuery q(m_db);
        return q.exec(sql) && q.next() ? q.value(0) : QVariant();
    }

private:
    QString m_name = QStringLiteral("raw-%1").arg(++s_count);
    QSqlDatabase m_db;
    static inline int s_count = 0;
};

/// The schema as version `version` shipped it: its scripts and its version number.
bool createAtVersion(RawDatabase &raw, Backend backend, int version)
{
    for (int v = 1; v <= version; ++v)
        for (const QString &statement : Schema::statements(v, backend))
            if (!raw.exec(statement))
                return false;
    return raw.exec(QStringLiteral("INSERT INTO musb_meta (key, value) VALUES ('schema_version', '%1')").arg(version));
}

/// "Old home" in the layout of versions 4 to 6: a hall, a class, a resident r1; its row id (null
/// when a row could not be written).
QVariant oldHome(RawDatabase &raw)
{
    const bool ok = raw.exec(QStringLiteral(
        "INSERT INTO homes (name, own_room_weight, robot_start_region, robot_speed, sensing_range, dt, "
        "analyzer_dt, learned_slot, p_a, a, b, gamma, alpha, cooldown, search_seconds_per_m2, h_drives, "
        "map_path, created_at) VALUES ('Old home', 0.4, 'hall', 0.6, 1.8, 10, 30, 300, 0.9, 0.7, 0.9, 0.99, "
        "0.1, 4, 1, 1, '', 1700000000000)"));
    const QVariant id = raw.scalar(QStringLiteral("SELECT id FROM homes"));
    if (!ok || id.isNull()
        || !raw.exec(QStringLiteral("INSERT INTO room_classes VALUES (?, 'common', 0, 'Common', 0.4, 0, '', NULL)"), {id})
        || !raw.exec(QStringLiteral("INSERT INTO regions (home_id, region_key, ord, name, class_key, polygon, "
                                    "robot_allowed, robot_quiet) VALUES (?, 'hall', 0, 'Hall', 'common', "
                                    "'[[0,0],[5,0],[5,4],[0,4],[0,0]]', 1, '[]')"), {id})
        || !raw.exec(QStringLiteral("INSERT INTO residents (home_id, resident_key, ord, name, room, speed) "
                                    "VALUES (?, 'r1', 0, 'Alice', 'hall', 0.15)"), {id}))
        return {};
    return id;
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

} // namespace

class TestStoreSchema : public storetest::StoreTest
{
    Q_OBJECT

private:
    /// A valid SQLite store with one home, closed (its WAL folded back into the file).
    QString validSqliteFile(int rooms)
    {
        const QString path = m_dir.filePath(QStringLiteral("valid%1.sqlite").arg(++m_count));
        Store store(path, OpenOptions{true, {}, true});
        store.importHome(storetest::corridorHome("Maple", rooms));
        return path;
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void locations_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("postgres");
        QTest::addColumn<QString>("host");
        QTest::addColumn<int>("port");
        QTest::addColumn<QString>("database");
        QTest::addColumn<QString>("user");
        QTest::addColumn<QString>("password");
        QTest::addColumn<QString>("options");
        QTest::addColumn<QString>("display");
        QTest::newRow("url") << "postgresql://musb:s3cret@db.example:5433/care" << true << "db.example" << 5433
                             << "care" << "musb" << "s3cret" << "" << "postgresql://musb@db.example:5433/care";
        QTest::newRow("short scheme, default port") << "postgres://nurse@10.0.0.2/home" << true << "10.0.0.2" << 5432
                                                    << "home" << "nurse" << "" << "" << "postgresql://nurse@10.0.0.2:5432/home";
        QTest::newRow("escaped password") << "postgresql://u:p%40ss%2Fw@h/d" << true << "h" << 5432 << "d" << "u"
                                          << "p@ss/w" << "" << "postgresql://u@h:5432/d";
        QTest::newRow("IPv6") << "postgresql://u@[::1]:5433/d" << true << "::1" << 5433 << "d" << "u" << "" << ""
                              << "postgresql://u@[::1]:5433/d";
        QTest::newRow("options") << "postgresql://u@h:1/d?sslmode=verify-full&connect_timeout=2" << true << "h" << 1
                                 << "d" << "u" << "" << "sslmode=verify-full;connect_timeout=2" << "postgresql://u@h:1/d";
    }
    void locations()
    {
        STORETEST_SQLITE_HALF();
        QFETCH(QString, text);
        QFETCH(bool, postgres);
        qunsetenv("PGPASSWORD");
        const Location l = Location::parse(text);
        QCOMPARE(l.backend == Backend::Postgres, postgres);
        QTEST(l.host, "host");
        QTEST(l.port, "port");
        QTEST(l.database, "database");
        QTEST(l.user, "user");
        QTEST(l.password, "password");
        QTEST(l.options, "options");
        QTEST(l.display(), "display");
        QVERIFY(!l.display().contains(u"s3cret"));
    }

    void passwordFromTheEnvironment()
    {
        STORETEST_SQLITE_HALF();
        qputenv("PGPASSWORD", "from-env");
        QCOMPARE(Location::parse(QStringLiteral("postgresql://u@h/d")).password, QStringLiteral("from-env"));
        QCOMPARE(Location::parse(QStringLiteral("postgresql://u:given@h/d")).password, QStringLiteral("given"));
        qunsetenv("PGPASSWORD");
    }

    void aFileLocationIsAbsolute()
    {
        STORETEST_SQLITE_HALF();
        const Location l = Location::parse(QStringLiteral("care.sqlite"));
        QCOMPARE(l.backend, Backend::Sqlite);
        QCOMPARE(l.path, QDir::current().absoluteFilePath(QStringLiteral("care.sqlite")));
        QVERIFY(Location::defaultSqlite().path.endsWith(u"/musb-studio/musb.sqlite"));
    }

    void badLocations_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        QTest::newRow("no database") << "postgresql://u:pw@h:5432" << "names no database";
        QTest::newRow("no host") << "postgresql:///d" << "names no host";
        QTest::newRow("unknown option") << "postgresql://u@h/d?colour=red" << "unknown option \"colour\"";
        QTest::newRow("other scheme") << "mysql://u@h/d" << "unknown kind of database \"mysql\"";
        QTest::newRow("empty") << "" << "no database given";
    }
    void badLocations()
    {
        STORETEST_SQLITE_HALF();
        QFETCH(QString, text);
        QFETCH(QString, message);
        try {
            Location::parse(text);
            QFAIL("parsed");
        } catch (const StoreError &e) {
            QVERIFY2(e.message().contains(message), qPrintable(e.message()));
            QVERIFY(!e.message().contains(u"pw@"));
        }
    }

    void theShippedScripts()
    {
        STORETEST_SQLITE_HALF();
        QVERIFY(Schema::latest() >= 2);
        const QStringList v1 = Schema::statements(1, Backend::Sqlite);
        QVERIFY(v1.size() >= 10);
        for (const QString &statement : v1) {
            QVERIFY2(!statement.contains(u"--") && !statement.contains(u"{{"), qPrintable(statement));
            QVERIFY(!statement.endsWith(u';'));
        }
        QVERIFY(Schema::statements(1, Backend::Postgres).join(u' ').contains(u"BIGSERIAL PRIMARY KEY"));
        QVERIFY(Schema::statements(Schema::latest() + 1, Backend::Sqlite).isEmpty());
    }

    void aVersion1DatabaseIsUpgraded_data() { storetest::addBackendRows(); }
    void aVersion1DatabaseIsUpgraded()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        {
            // The database as version 1 of the program left it: its script and rows in its layout.
            RawDatabase raw(db);
            for (const QString &statement : Schema::statements(1, backend))
                QVERIFY(raw.exec(statement));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO musb_meta (key, value) VALUES ('schema_version', '1')")));
            QVERIFY(raw.exec(QStringLiteral(
                "INSERT INTO homes (name, own_room_weight, robot_start_region, robot_speed, sensing_range, dt, "
                "analyzer_dt, learned_slot, p_a, a, b, gamma, alpha, cooldown, search_seconds_per_m2, h_drives, map_path, "
                "created_at) VALUES ('Old home', 0.4, 'hall', 0.6, 1.8, 10, 30, 300, 0.9, 0.7, 0.9, 0.99, 0.1, 4, 1, 1, '', "
                "1700000000000)")));
            const qint64 id = raw.scalar(QStringLiteral("SELECT id FROM homes")).toLongLong();
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO room_classes VALUES (?, 'private', 0, 'Private', 0.6, 1, '', NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO room_classes VALUES (?, 'common', 1, 'Common', 0.4, 0, '', NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO regions VALUES (?, 'hall', 0, 'Hall', 'common', "
                                            "'[[0,0],[5,0],[5,4],[0,4],[0,0]]', 1, '[]', NULL, NULL, NULL, NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO regions VALUES (?, 'p1', 1, 'Room 1', 'private', "
                                            "'[[5,0],[9,0],[9,4],[5,4],[5,0]]', 1, '[]', NULL, NULL, NULL, NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO doorways VALUES (?, 'd1', 0, 'hall', 'p1', 5, 1, 5, 2, 0, NULL, NULL, NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO residents VALUES (?, 'r1', 0, 'Alice', 'p1', 0.15, NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO schedule_items VALUES (?, 'r1', 0, 28800, 32400, 'hall', 1, "
                                            "'Breakfast', 'mon,fri', '', NULL)"), {id}));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO detections (home_id, resident, region, day, time_of_day, recorded_at) "
                                            "VALUES (?, 'r1', 'hall', ?, 36000, 1700000000000)"),
                             {id, QDate::currentDate().toString(Qt::ISODate)}));
        }
        Store store(db);
        QCOMPARE(store.schemaVersion(), Schema::latest());
        const StoredHome home = store.loadHome(QStringLiteral("Old home"));
        QCOMPARE(home.version, qint64(1)); // v2's row version starts at 1 for existing homes
        QCOMPARE(home.updatedAt, QDateTime::fromMSecsSinceEpoch(1700000000000));
        QCOMPARE(home.document.home.regions.size(), size_t(2));
        QCOMPARE(home.document.home.residents[0].schedule[0].days, (std::vector<Weekday>{Weekday::Mon, Weekday::Fri}));
        // Version 3's musb-belief parameters: the specification's defaults, which the old program planned with.
        QCOMPARE(home.document.home.params.searchDetectProb, Parameters().searchDetectProb);
        QCOMPARE(home.document.home.params.dwellMinutes, Parameters().dwellMinutes);
        QCOMPARE(store.detections(QStringLiteral("Old home"), storetest::dateOf(QDate::currentDate())).size(), size_t(1));
        QCOMPARE(store.retentionDays(), 30);
        // What version 2 added works.
        store.recordPlan(QStringLiteral("Old home"), Date{2024, 5, 1}, {"r1"}, "{}", QStringLiteral("ws://robot"));
        QCOMPARE(store.plans(QStringLiteral("Old home")).size(), size_t(1));
        StoredHome edited = home;
        edited.document.home.regions[0].name = "Entrance hall";
        QCOMPARE(store.saveHome(QStringLiteral("Old home"), edited.document, home.version), qint64(2));
    }

    void aVersion3DatabaseBecomesOneLevel_data() { storetest::addBackendRows(); }
    void aVersion3DatabaseBecomesOneLevel()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        {
            // Version 3 as it shipped: its scripts, and two homes in its layout.
            RawDatabase raw(db);
            for (int v = 1; v <= 3; ++v)
                for (const QString &statement : Schema::statements(v, backend))
                    QVERIFY(raw.exec(statement));
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO musb_meta (key, value) VALUES ('schema_version', '3')")));
            for (const char *name : {"Old home", "Other home"}) {
                QVERIFY(raw.exec(QStringLiteral(
                    "INSERT INTO homes (name, own_room_weight, robot_start_region, robot_speed, sensing_range, dt, "
                    "analyzer_dt, learned_slot, p_a, a, b, gamma, alpha, cooldown, search_seconds_per_m2, h_drives, "
                    "map_path, extra_musb, created_at, search_detect_prob, dwell_minutes) VALUES (?, 0.4, 'hall', 0.6, "
                    "1.8, 10, 30, 300, 0.9, 0.7, 0.9, 0.99, 0.1, 4, 1, 1, 'floor.yaml', '{\"site\":\"Maple\"}', "
                    "1700000000000, 0.8, 20)"),
                    {QString::fromLatin1(name)}));
                const QVariant id = raw.scalar(QStringLiteral("SELECT max(id) FROM homes"));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO room_classes VALUES (?, 'private', 0, 'Private', 0.6, 1, '', NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO room_classes VALUES (?, 'common', 1, 'Common', 0.4, 0, '', NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO regions VALUES (?, 'hall', 0, 'Hall', 'common', "
                                                "'[[0,0],[5,0],[5,4],[0,4],[0,0]]', 1, '[[0,3600]]', NULL, "
                                                "'{\"floor\":\"oak\"}', NULL, NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO regions VALUES (?, 'p1', 1, 'Room 1', 'private', "
                                                "'[[5,0],[9,0],[9,4],[5,4],[5,0]]', 1, '[]', NULL, NULL, NULL, NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO doorways VALUES (?, 'd1', 0, 'hall', 'p1', 5, 1, 5, 2, 1, NULL, NULL, NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO residents VALUES (?, 'r1', 0, 'Alice', 'p1', 0.2, NULL)"), {id}));
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO schedule_items VALUES (?, 'r1', 0, 28800, 32400, 'hall', 1, "
                                                "'Breakfast', 'mon,fri', '', NULL)"), {id}));
            }
        }
        Store store(db);
        QCOMPARE(store.schemaVersion(), Schema::latest());
        for (const char *name : {"Old home", "Other home"}) {
            const doc::HomeDocument d = store.loadHome(QString::fromLatin1(name)).document;
            const Home &h = d.home;
            // Everything version 3 held is kept …
            QCOMPARE(h.name, std::string(name));
            QCOMPARE(h.params.searchDetectProb, 0.8);
            QCOMPARE(h.params.dwellMinutes, 20.0);
            QCOMPARE(d.mapPath, QStringLiteral("floor.yaml"));
            QCOMPARE(d.extraMusb.value(u"site").toString(), QStringLiteral("Maple"));
            QCOMPARE(h.classes.size(), size_t(2));
            QCOMPARE(h.regions.size(), size_t(2));
            QCOMPARE(h.regions[0].robotQuiet.size(), size_t(1));
            QCOMPARE(d.extraFeatureProperties.value(QStringLiteral("hall")).value(u"floor").toString(), QStringLiteral("oak"));
            QVERIFY(h.doorways[0].closed);
            QCOMPARE(h.residents[0].speed, 0.2);
            QCOMPARE(h.residents[0].schedule.size(), size_t(1));
            // … and the home is one level, L0, as a file without levels is.
            QVERIFY(h.levels.empty());
            QVERIFY(h.connectors.empty());
            QCOMPARE(h.levelCount(), 1);
            QCOMPARE(h.firstLevelId(), std::string("L0"));
            for (const Region &r : h.regions)
                QVERIFY(r.level.empty());
            QVERIFY(h.doorways[0].level.empty());
            QVERIFY(h.residents[0].stairs);
            const QByteArray file = doc::serializeHome(d);
            for (const char *member : {"\"levels\"", "\"level\"", "\"stairs\"", "\"stops\""})
                QVERIFY2(!file.contains(member), member);
        }
        // The migrated database takes levels and connectors.
        const doc::LoadResult three = doc::loadHomeFile(QStringLiteral(MUSB_TEST_DATA "/homefile/levels.json"));
        QVERIFY(three.ok());
        store.importHome(*three.document);
        QCOMPARE(doc::serializeHome(store.loadHome(QStringLiteral("Three floors")).document),
                 doc::serializeHome(*three.document));
    }

    void aVersion4DatabaseKeepsItsDetectionsAsTheRobots_data() { storetest::addBackendRows(); }
    void aVersion4DatabaseKeepsItsDetectionsAsTheRobots()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        const QString today = QDate::currentDate().toString(Qt::ISODate);
        {
            // Version 4 as it shipped: its scripts, a home and two detections in its layout.
            RawDatabase raw(db);
            QVERIFY(createAtVersion(raw, backend, 4));
            const QVariant id = oldHome(raw);
            QVERIFY(!id.isNull());
            for (const char *time : {"36000", "39600"})
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO detections (home_id, resident, region, day, time_of_day, "
                                                "recorded_at) VALUES (?, 'r1', 'hall', ?, ?, 1700000000000)"),
                                 {id, today, QString::fromLatin1(time).toDouble()}));
        }
        {
            Store store(db);
            QCOMPARE(store.openedVersion(), 4);
            QCOMPARE(store.schemaVersion(), Schema::latest());
            const Date day = storetest::dateOf(QDate::currentDate());
            std::vector<Detection> seen = store.detections(QStringLiteral("Old home"), day);
            QCOMPARE(seen.size(), size_t(2));
            for (const Detection &d : seen)
                QCOMPARE(d.source, DetectionSource::Robot);
            QCOMPARE(seen[1].time, 39600.0);
            // The migrated table takes a staff sighting beside them.
            store.addDetections(QStringLiteral("Old home"), day, {{"r1", "hall", 40000, DetectionSource::Staff}});
            seen = store.detections(QStringLiteral("Old home"), day);
            QCOMPARE(seen.size(), size_t(3));
            QCOMPARE(seen[2].source, DetectionSource::Staff);
        }
        {
            // A source no program writes is a fault that names it, not a robot's detection.
            RawDatabase raw(db);
            QVERIFY(raw.exec(QStringLiteral("UPDATE detections SET source = 'camera' WHERE time_of_day = 39600")));
        }
        Store store(db);
        try {
            store.detections(QStringLiteral("Old home"), storetest::dateOf(QDate::currentDate()));
            QFAIL("a detection of an unknown source was read");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::Damaged);
            QVERIFY2(e.message().contains(u"\"camera\"") && e.message().contains(today), qPrintable(e.message()));
        }
    }

    // Version 7 (SPEC §15): the days an older program learned went into the all-days tables only,
    // so they do not count as days seen of their weekday; a day learned now does.
    void aVersion6DatabasesLearnedDaysAreNotWeekdaysSeen_data() { storetest::addBackendRows(); }
    void aVersion6DatabasesLearnedDaysAreNotWeekdaysSeen()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        {
            RawDatabase raw(db);
            QVERIFY(createAtVersion(raw, backend, 6));
            const QVariant id = oldHome(raw);
            QVERIFY(!id.isNull());
            for (const char *monday : {"2024-03-04", "2024-03-11", "2024-03-18"})
                QVERIFY(raw.exec(QStringLiteral("INSERT INTO learned_days (home_id, day, learned_at, detections) "
                                                "VALUES (?, ?, 1700000000000, 1)"),
                                 {id, QString::fromLatin1(monday)}));
        }
        Store store(db);
        QCOMPARE(store.openedVersion(), 6);
        store.setRetentionDays(36500);
        const QString home = QStringLiteral("Old home");
        const Home h = store.loadHome(home).document.home;
        QCOMPARE(store.learnedBehaviour(home, h).daysSeen(Weekday::Mon), 0);
        QVERIFY(!store.learn(home, Date{2024, 3, 4}).learned); // learned before: still once
        store.addDetections(home, Date{2024, 3, 25}, {{"r1", "hall", 36000}});
        const LearnOutcome now = store.learn(home, Date{2024, 3, 25});
        QVERIFY(now.learned);
        QCOMPARE(now.daysSeen[size_t(Weekday::Mon)], 1);
        QCOMPARE(store.learnedBehaviour(home, h).daysSeen(Weekday::Mon), 1);
        QVERIFY(store.learnedBehaviour(home, h).hasWeekdayTable("r1", Weekday::Mon));
    }

    void aVersion7HomePlansAsBeforeAndKeepsTheRobotsSearches_data() { storetest::addBackendRows(); }
    void aVersion7HomePlansAsBeforeAndKeepsTheRobotsSearches()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        {
            RawDatabase raw(db);
            QVERIFY(createAtVersion(raw, backend, 7));
            QVERIFY(!oldHome(raw).isNull());
        }
        Store store(db);
        QCOMPARE(store.openedVersion(), 7);
        QCOMPARE(store.schemaVersion(), Schema::latest());
        store.setRetentionDays(36500);
        const QString home = QStringLiteral("Old home");
        // learned_min_days was SPEC's default before it was the home's.
        QCOMPARE(store.loadHome(home).document.home.params.learnedMinDays, 3);
        // The new table takes the robot's searches, and the night learns from them.
        const Date day{2024, 3, 4};
        QVERIFY(store.searches(home, day).empty());
        store.addSearches(home, day, {{"hall", 36000, 36200}});
        QCOMPARE(store.searches(home, day).size(), size_t(1));
        const LearnOutcome night = store.learn(home, day);
        QCOMPARE(night.searches, 1);
        QCOMPARE(night.missedLooks, 1); // r1 was not seen in the hall then
        QCOMPARE(night.minDays, 3);
    }

    void aMapAnOlderProgramStoredGetsItsDigestAndIsThenComparedByIt_data() { storetest::addBackendRows(); }
    void aMapAnOlderProgramStoredGetsItsDigestAndIsThenComparedByIt()
    {
        STORETEST_DATABASE(db);
        const Backend backend = Location::parse(db).backend;
        const QByteArray yaml = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
        const QByteArray image = QByteArray("P5\n2 2\n255\n") + QByteArray(4, char(200));
        {
            RawDatabase raw(db);
            QVERIFY(createAtVersion(raw, backend, 8));
            const QVariant id = oldHome(raw);
            QVERIFY(!id.isNull());
            QVERIFY(raw.exec(QStringLiteral("INSERT INTO map_underlays (home_id, yaml, image_name, image) VALUES (?, ?, 'm.pgm', ?)"),
                             {id, yaml, image}));
        }
        const auto digest = [&] {
            RawDatabase raw(db);
            return raw.scalar(QStringLiteral("SELECT image_sha256 FROM map_underlays"));
        };
        Store store(db);
        QCOMPARE(store.openedVersion(), 8);
        const QString home = QStringLiteral("Old home");
        StoredHome loaded = store.loadHome(home);
        QVERIFY(loaded.document.map && loaded.document.map->image == image);
        QVERIFY(digest().isNull()); // as the older program left it
        // The next save that carries the map writes it again, with its digest.
        loaded.version = store.saveHome(home, loaded.document, loaded.version);
        QCOMPARE(digest().toString().toLatin1(), QCryptographicHash::hash(image, QCryptographicHash::Sha256).toHex());
        QVERIFY(store.mapUnderlay(home)->image == image);
        // From then on a save compares the map by its digest and reads no image: bytes changed
        // behind the program's back (as a read would have found them) stay as they are.
        {
            RawDatabase raw(db);
            QVERIFY(raw.exec(QStringLiteral("UPDATE map_underlays SET image = ?"), {QByteArray("elsewhere")}));
        }
        loaded.version = store.saveHome(home, loaded.document, loaded.version);
        QCOMPARE(store.mapUnderlay(home)->image, QByteArray("elsewhere"));
        // A changed map is written.
        loaded.document.map->image[12] = char(10);
        store.saveHome(home, loaded.document, loaded.version);
        QCOMPARE(store.mapUnderlay(home)->image, loaded.document.map->image);
    }

    void aNewerDatabaseIsRefusedAndLeftUntouched_data() { storetest::addBackendRows(); }
    void aNewerDatabaseIsRefusedAndLeftUntouched()
    {
        STORETEST_DATABASE(db);
        {
            Store store(db, OpenOptions{true, {}, true});
            store.importHome(storetest::corridorHome("Maple", 3));
            // Expired personal data: an open that went ahead would purge it.
            store.setRetentionDays(36500);
            store.addDetections(QStringLiteral("Maple"), Date{2001, 1, 1}, {{"r1", "lounge", 600}});
            store.setRetentionDays(30);
        }
        {
            RawDatabase raw(db);
            QVERIFY(raw.exec(QStringLiteral("UPDATE musb_meta SET value = '99' WHERE key = 'schema_version'")));
        }
        const Location location = Location::parse(db);
        const QByteArray before = location.backend == Backend::Sqlite ? storetest::fileHash(location.path) : QByteArray();
        for (bool create : {false, true}) {
            const std::optional<StoreError> e = refusal(db, OpenOptions{create, {}, true});
            QVERIFY2(e, "a newer database was opened");
            QCOMPARE(e->kind(), StoreError::Kind::Newer);
            QVERIFY2(e->message().contains(u"99") && e->message().contains(u"newer") && e->message().contains(u"untouched"),
                     qPrintable(e->message()));
        }
        if (location.backend == Backend::Sqlite)
            QCOMPARE(storetest::fileHash(location.path), before);
        RawDatabase raw(db);
        QCOMPARE(raw.scalar(QStringLiteral("SELECT value FROM musb_meta WHERE key = 'schema_version'")).toString(), QStringLiteral("99"));
        QCOMPARE(raw.scalar(QStringLiteral("SELECT count(*) FROM detections")).toInt(), 1);
    }

    void aDamagedFileIsRefusedAndLeftUntouched_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::newRow("random bytes") << "random";
        QTest::newRow("a text file") << "text";
        QTest::newRow("truncated to half") << "half";
        QTest::newRow("truncated inside a page") << "ragged";
        QTest::newRow("pages zeroed") << "zeroed";
        QTest::newRow("header overwritten") << "header";
    }
    void aDamagedFileIsRefusedAndLeftUntouched()
    {
        STORETEST_SQLITE_HALF();
        QFETCH(QString, damage);
        const QString path = validSqliteFile(60);
        QByteArray bytes = readFile(path);
        QVERIFY(bytes.size() >= 8 * 4096);
        if (damage == u"random") {
            for (char &c : bytes)
                c = char(QRandomGenerator::global()->bounded(256));
        } else if (damage == u"text") {
            bytes = "{\"type\": \"FeatureCollection\", \"features\": []}\n";
        } else if (damage == u"half") {
            bytes.truncate(bytes.size() / 2 / 4096 * 4096);
        } else if (damage == u"ragged") {
            bytes.truncate(bytes.size() - 1000);
        } else if (damage == u"zeroed") {
            std::fill(bytes.begin() + 4096, bytes.begin() + 6 * 4096, '\0');
        } else {
            std::fill(bytes.begin(), bytes.begin() + 16, 'x');
        }
        writeFile(path, bytes);
        const QByteArray before = storetest::fileHash(path);
        for (bool create : {false, true}) {
            const std::optional<StoreError> e = refusal(path, OpenOptions{create, {}, true});
            QVERIFY2(e, "a damaged file was opened");
            QCOMPARE(e->kind(), StoreError::Kind::Damaged);
            QVERIFY2(e->message().startsWith(path), qPrintable(e->message()));
            QCOMPARE(storetest::fileHash(path), before);
            QVERIFY(!QFile::exists(path + QStringLiteral("-wal")) || QFileInfo(path + QStringLiteral("-wal")).size() == 0);
        }
        // Opened for reading only (no scan of the whole file), the damage shows when it is read.
        try {
            OpenOptions read;
            read.readOnly = true;
            Store store(path, read);
            store.loadHome(QStringLiteral("Maple"));
            QFAIL("a damaged file was read");
        } catch (const StoreError &e) {
            QCOMPARE(e.kind(), StoreError::Kind::Damaged);
        }
        QCOMPARE(storetest::fileHash(path), before);
    }

    void otherFilesAreRefused()
    {
        STORETEST_SQLITE_HALF();
        const QString foreign = m_dir.filePath(QStringLiteral("foreign.sqlite"));
        {
            RawDatabase raw(foreign);
            QVERIFY(raw.exec(QStringLiteral("CREATE TABLE invoices (id INTEGER PRIMARY KEY, total REAL)")));
        }
        const QByteArray hash = storetest::fileHash(foreign);
        const std::optional<StoreError> alien = refusal(foreign, OpenOptions{true, {}, true});
        QVERIFY2(alien, "a foreign database was opened");
        QCOMPARE(alien->kind(), StoreError::Kind::Damaged);
        QVERIFY2(alien->message().contains(u"not an M-USB Studio database"), qPrintable(alien->message()));
        QCOMPARE(storetest::fileHash(foreign), hash);

        const QString missing = m_dir.filePath(QStringLiteral("missing.sqlite"));
        const std::optional<StoreError> absent = refusal(missing);
        QVERIFY2(absent, "a missing file was opened");
        QCOMPARE(absent->kind(), StoreError::Kind::Unavailable);
        QVERIFY2(absent->message().contains(u"there is no database at"), qPrintable(absent->message()));
        QVERIFY(!QFile::exists(missing));

        const QString empty = m_dir.filePath(QStringLiteral("empty.sqlite"));
        writeFile(empty, {});
        QVERIFY_THROWS_EXCEPTION(StoreError, Store{empty});
        QCOMPARE(QFileInfo(empty).size(), 0);
        Store created(empty, OpenOptions{true, {}, true}); // nothing to lose: init may use it
        QCOMPARE(created.schemaVersion(), Schema::latest());
    }

    void aWrongPasswordIsReported()
    {
        STORETEST_POSTGRES_HALF();
        STORETEST_REQUIRE_POSTGRES(m_pg);
        QUrl url(m_pg.baseUrl());
        url.setPassword(QStringLiteral("certainly-wrong"));
        const std::optional<StoreError> e = refusal(url.toString());
        QVERIFY2(e, "connected with a wrong password");
        QCOMPARE(e->kind(), StoreError::Kind::Unavailable);
        QVERIFY2(e->message().contains(u"password authentication failed"), qPrintable(e->message()));
        QVERIFY(!e->message().contains(u"certainly-wrong"));
    }

    void anUnreachableServerIsReported()
    {
        STORETEST_SQLITE_HALF();
        // Port 1 on loopback: nothing listens there, the connection is refused at once.
        QElapsedTimer timer;
        timer.start();
        const std::optional<StoreError> e = refusal(QStringLiteral("postgresql://musb:pw@127.0.0.1:1/musb"));
        QVERIFY2(e, "connected to nothing");
        QCOMPARE(e->kind(), StoreError::Kind::Unavailable);
        QVERIFY2(e->message().startsWith(u"cannot connect to postgresql://musb@127.0.0.1:1/musb"), qPrintable(e->message()));
        QVERIFY2(e->message().contains(u"refused"), qPrintable(e->message()));
        QVERIFY(timer.elapsed() < 6000);
    }
};

STORETEST_MAIN(TestStoreSchema)
#include "tst_storeschema.moc"
