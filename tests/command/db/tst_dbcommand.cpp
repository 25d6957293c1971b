// `musb db …`, `musb detect`, `musb learn` and `--db DB --home NAME` (SPEC §8, §10), driving the
// real binary: a clear message and exit 1 for every database that cannot be used, nothing overwritten.

#include "../musbprocess.h"
#include "storetestsupport.h"

#include "document/homefile.h"
#include "document/mapunderlay.h"
#include "store/schema.h"
#include "store/store.h"

#include <QDate>
#include <QLocale>
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QTest>

using namespace musb;

namespace {

musbtest::Run cli(const QStringList &arguments)
{
    return musbtest::runMusb(arguments);
}

QString today(int offset = 0)
{
    return QDate::currentDate().addDays(offset).toString(Qt::ISODate);
}

QString stderrOf(const musbtest::Run &run)
{
    return QString::fromUtf8(run.err);
}

/// The nav2 map, 200 × 150 px at 0.05 m from [−2, −1, 0]: dir/maps/floor.yaml + .pgm.
void writeFloorMap(const QString &dir)
{
    QDir().mkpath(QDir(dir).filePath(QStringLiteral("maps")));
    QByteArray pgm = "P5\n200 150\n255\n";
    for (int i = 0; i < 200 * 150; ++i)
        pgm.append(char(i % 200 == 0 ? 0 : 254));
    QFile image(QDir(dir).filePath(QStringLiteral("maps/floor.pgm")));
    image.open(QIODevice::WriteOnly);
    image.write(pgm);
    QFile yaml(QDir(dir).filePath(QStringLiteral("maps/floor.yaml")));
    yaml.open(QIODevice::WriteOnly);
    yaml.write("image: floor.pgm\nresolution: 0.05\norigin: [-2.0, -1.0, 0.0]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

/// The default home with musb.map set, written to dir/home.json.
QString homeWithMap(const QString &dir, const QString &mapPath)
{
    QJsonObject home = musbtest::defaultHomeJson();
    QJsonObject musb = home[QStringLiteral("musb")].toObject();
    musb[QStringLiteral("map")] = mapPath;
    home[QStringLiteral("musb")] = musb;
    const QString path = QDir(dir).filePath(QStringLiteral("home.json"));
    QFile file(path);
    file.open(QIODevice::WriteOnly);
    file.write(QJsonDocument(home).toJson());
    return path;
}

QStringList filesUnder(const QString &dir)
{
    QStringList out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        out << QDir(dir).relativeFilePath(it.next());
    out.sort();
    return out;
}

} // namespace

class TestDbCommand : public storetest::StoreTest
{
    Q_OBJECT

private:
    /// A database holding the default home.
    void importDefault(const QString &db)
    {
        const musbtest::Run run = cli({QStringLiteral("db"), QStringLiteral("import"), QStringLiteral("--db"), db, musbtest::defaultHome()});
        QVERIFY2(run.exitCode == 0, run.err.constData());
    }

    QString m_name;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_name = musbtest::defaultHomeJson()[QStringLiteral("musb")].toObject()[QStringLiteral("name")].toString();
        QVERIFY(!m_name.isEmpty());
        // The user's own database (no --db) goes to a folder of the test's.
        qputenv("XDG_DATA_HOME", m_dir.filePath(QStringLiteral("data")).toUtf8());
    }

    void initImportListExport_data() { storetest::addBackendRows(); }
    void initImportListExport()
    {
        STORETEST_DATABASE(db);
        musbtest::Run run = cli({"db", "init", "--db", db, "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("schema_version")].toInt(), store::Schema::latest());
        QCOMPARE(run.json()[QStringLiteral("previous_version")].toInt(), 0);
        run = cli({"db", "init", "--db", db, "--retention-days", "45", "--json"});
        QCOMPARE(run.json()[QStringLiteral("previous_version")].toInt(), store::Schema::latest());
        QCOMPARE(run.json()[QStringLiteral("retention_days")].toInt(), 45);

        run = cli({"db", "import", "--db", db, musbtest::defaultHome(), "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("residents")].toInt(), 25);
        qInfo("db import of the default home: %.1f ms", run.json()[QStringLiteral("ms")].toDouble());
        run = cli({"db", "import", "--db", db, musbtest::defaultHome()});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(stderrOf(run).contains(m_name) && stderrOf(run).contains(u"replace"), run.err.constData());
        run = cli({"db", "import", "--db", db, musbtest::defaultHome(), "--replace"});
        QVERIFY2(run.exitCode == 0 && run.out.startsWith("replaced"), run.err.constData());

        run = cli({"db", "list", "--db", db, "--json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonArray homes = run.json()[QStringLiteral("homes")].toArray();
        QCOMPARE(homes.size(), 1);
        QCOMPARE(homes[0][QStringLiteral("name")].toString(), m_name);
        QCOMPARE(homes[0][QStringLiteral("version")].toInt(), 2);
        const QString password = QUrl(db).password();
        QVERIFY(password.isEmpty() || !run.out.contains(password.toUtf8()));

        const QString output = m_dir.filePath(QStringLiteral("export%1/home.json").arg(m_count));
        QDir().mkpath(QFileInfo(output).absolutePath());
        run = cli({"db", "export", "--db", db, "--home", m_name, "--output", output});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const doc::LoadResult original = doc::loadHomeFile(musbtest::defaultHome());
        const doc::LoadResult exported = doc::loadHomeFile(output);
        QVERIFY(original.ok() && exported.ok());
        QCOMPARE(storetest::difference(*original.document, *exported.document), QString());
    }

    void plansUseTheDaysDetectionsAndTheLearnedBehaviour_data() { storetest::addBackendRows(); }
    void plansUseTheDaysDetectionsAndTheLearnedBehaviour()
    {
        STORETEST_DATABASE(db);
        importDefault(db);
        // Today: r01 seen in the TV room at 13:10; the plan from the database knows it.
        musbtest::Run run = cli({"detect", "--db", db, "--home", m_name, "r01@tv@13:10", "r01@games@13:12:30", "--date", today()});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QStringList query{"--find", "r01,r02", "--at", "13:30", "--deadline", "14:00", "--date", today(), "--json"};
        const musbtest::Run fromDb = cli(QStringList{"plan", "--db", db, "--home", m_name} + query);
        const musbtest::Run fromFile = cli(QStringList{"plan", musbtest::defaultHome(), "--seen", "r01@tv@13:10",
                                                        "--seen", "r01@games@13:12:30"} + query);
        QVERIFY2(fromDb.exitCode == 0, fromDb.err.constData());
        QVERIFY2(fromFile.exitCode == 0, fromFile.err.constData());
        QCOMPARE(fromDb.json()[QStringLiteral("actions")], fromFile.json()[QStringLiteral("actions")]);
        QCOMPARE(fromDb.json()[QStringLiteral("value")].toDouble(), fromFile.json()[QStringLiteral("value")].toDouble());

        // Yesterday r02 was in the garden at 10:02; learning it moves L_l by Eq. 6.
        run = cli({"detect", "--db", db, "--home", m_name, "r02@garden@10:02", "--date", today(-1)});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        run = cli({"learn", "--db", db, "--home", m_name, "--date", today(-1), "--json"});
        QVERIFY2(run.exitCode == 0 && run.json()[QStringLiteral("learned")].toBool(), run.err.constData());
        // What it learned, per weekday (SPEC §15): one day of yesterday's weekday, none of another.
        const QString weekday = QLocale::c().toString(QDate::currentDate().addDays(-1), QStringLiteral("ddd")).toLower();
        QCOMPARE(run.json()[QStringLiteral("weekday")].toString(), weekday);
        QCOMPARE(run.json()[QStringLiteral("days_seen")].toObject()[weekday].toInt(), 1);
        const QString thisDay = QLocale::c().toString(QDate::currentDate(), QStringLiteral("ddd")).toLower();
        QCOMPARE(run.json()[QStringLiteral("days_seen")].toObject()[thisDay].toInt(), 0);
        QCOMPARE(run.json()[QStringLiteral("min_days")].toInt(), 3); // the home's learned_min_days
        QCOMPARE(run.json()[QStringLiteral("detections")].toInt(), 1);
        QCOMPARE(run.json()[QStringLiteral("searches")].toInt(), 0); // no robot searched that day
        run = cli({"learn", "--db", db, "--home", m_name, "--date", today(-1)});
        QVERIFY2(run.exitCode == 0 && run.out.contains("nothing changed") && run.out.contains(weekday.toUtf8() + " 1")
                     && run.out.contains("used from 3 days"),
                 run.out.constData());

        run = cli({"inspect", "--db", db, "--home", m_name, "--resident", "r02", "--at", "10:04", "--component", "learned",
                    "--date", today(), "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject values = run.json()[QStringLiteral("values")].toObject();
        const double regions = values.size();
        QVERIFY(regions > 10);
        // α = 0.1 from the uniform 1/E: 0.1 + 0.9/E in the garden, 0.9/E elsewhere.
        QVERIFY(std::abs(values[QStringLiteral("garden")].toDouble() - (0.1 + 0.9 / regions)) < 1e-9);
        QVERIFY(std::abs(values[QStringLiteral("dining")].toDouble() - 0.9 / regions) < 1e-9);
        run = cli({"inspect", "--db", db, "--home", m_name, "--resident", "r02", "--at", "10:06", "--component", "learned",
                    "--date", today(), "--json"});
        QVERIFY(std::abs(run.json()[QStringLiteral("values")][QStringLiteral("garden")].toDouble() - 1 / regions) < 1e-9);
    }

    void staffSightingsKeepTheirSource_data() { storetest::addBackendRows(); }
    void staffSightingsKeepTheirSource()
    {
        STORETEST_DATABASE(db);
        importDefault(db);
        musbtest::Run run = cli({"detect", "--db", db, "--home", m_name, "r01@tv@13:10", "--date", today()});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        run = cli({"detect", "--db", db, "--home", m_name, "r02@garden@13:40", "--source", "staff", "--date", today(), "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("source")].toString(), QStringLiteral("staff"));
        QCOMPARE(run.json()[QStringLiteral("day_total")].toInt(), 2);

        run = cli({"detect", "--db", db, "--home", m_name, "--list", "--date", today(), "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("recorded")].toInt(), 0);
        const QJsonArray listed = run.json()[QStringLiteral("detections")].toArray();
        QCOMPARE(listed.size(), 2);
        QCOMPARE(listed[0][QStringLiteral("resident")].toString(), QStringLiteral("r01"));
        QCOMPARE(listed[0][QStringLiteral("source")].toString(), QStringLiteral("robot"));
        QCOMPARE(listed[1][QStringLiteral("resident")].toString(), QStringLiteral("r02"));
        QCOMPARE(listed[1][QStringLiteral("region")].toString(), QStringLiteral("garden"));
        QCOMPARE(listed[1][QStringLiteral("time")].toString(), QStringLiteral("13:40:00"));
        QCOMPARE(listed[1][QStringLiteral("source")].toString(), QStringLiteral("staff"));
        run = cli({"detect", "--db", db, "--home", m_name, "--list", "--date", today()});
        QVERIFY2(run.out.contains("r02 in garden  (staff)") && run.out.contains("r01 in tv  (robot)"), run.out.constData());

        // A staff sighting counts in the plan as the robot's detection does.
        const QStringList query{"--find", "r02,r05", "--at", "13:45", "--deadline", "14:15", "--date", today(), "--json"};
        const musbtest::Run fromDb = cli(QStringList{"plan", "--db", db, "--home", m_name} + query);
        const musbtest::Run fromFile = cli(QStringList{"plan", musbtest::defaultHome(), "--seen", "r01@tv@13:10",
                                                        "--seen", "r02@garden@13:40"} + query);
        QVERIFY2(fromDb.exitCode == 0 && fromFile.exitCode == 0, fromDb.err.constData());
        QCOMPARE(fromDb.json()[QStringLiteral("actions")], fromFile.json()[QStringLiteral("actions")]);

        // A bad source is a usage error that records nothing.
        run = cli({"detect", "--db", db, "--home", m_name, "r03@dining@08:30", "--source", "nurse", "--date", today()});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(stderrOf(run).contains(u"'nurse'") && stderrOf(run).contains(u"staff"), run.err.constData());
        run = cli({"detect", "--db", db, "--home", m_name, "--list", "--date", today(), "--json"});
        QCOMPARE(run.json()[QStringLiteral("day_total")].toInt(), 2);
        run = cli({"detect", "--help"});
        QVERIFY2(run.exitCode == 0 && run.out.contains("--source") && run.out.contains("staff"), run.out.constData());

        // forget removes the staff's sightings of a resident with the robot's.
        run = cli({"db", "forget", "--db", db, "--home", m_name, "r02", "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("detections")].toInt(), 1);
        run = cli({"detect", "--db", db, "--home", m_name, "--list", "--date", today(), "--json"});
        QCOMPARE(run.json()[QStringLiteral("detections")].toArray().size(), 1);
        QCOMPARE(run.json()[QStringLiteral("detections")][0][QStringLiteral("source")].toString(), QStringLiteral("robot"));
    }

    void forgetAResident_data() { storetest::addBackendRows(); }
    void forgetAResident()
    {
        STORETEST_DATABASE(db);
        importDefault(db);
        QCOMPARE(cli({"detect", "--db", db, "--home", m_name, "r03@dining@08:30", "--date", today()}).exitCode, 0);
        musbtest::Run run = cli({"db", "forget", "--db", db, "--home", m_name, "r03", "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY(run.json()[QStringLiteral("removed_from_home")].toBool());
        QCOMPARE(run.json()[QStringLiteral("detections")].toInt(), 1);
        run = cli({"db", "forget", "--db", db, "--home", m_name, "r03"});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(stderrOf(run).contains(u"\"r03\""), run.err.constData());
        run = cli({"plan", "--db", db, "--home", m_name, "--find", "r03", "--at", "13:30", "--deadline", "14:00"});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(stderrOf(run).contains(u"r03"), run.err.constData());
    }

    void unusableDatabasesAreReportedAndLeftUntouched_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("message");
        if (storetest::backends().contains(QStringLiteral("sqlite"))) {
            QTest::newRow("random bytes") << "random" << "is not an SQLite database";
            QTest::newRow("truncated") << "truncated" << "is truncated";
            QTest::newRow("newer schema") << "newer" << "newer than this program's";
            QTest::newRow("missing") << "missing" << "there is no database at";
            QTest::newRow("unreachable server") << "unreachable" << "cannot connect to postgresql://musb@127.0.0.1:1/musb";
        }
        if (storetest::backends().contains(QStringLiteral("postgresql")))
            QTest::newRow("wrong password") << "password" << "password authentication failed";
    }
    void unusableDatabasesAreReportedAndLeftUntouched()
    {
        QFETCH(QString, kind);
        QFETCH(QString, message);
        QString db = m_dir.filePath(QStringLiteral("bad%1.sqlite").arg(++m_count));
        if (kind == u"random" || kind == u"truncated" || kind == u"newer") {
            importDefault(db);
        }
        if (kind == u"random") {
            QFile f(db);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            QByteArray bytes(64 * 1024, '\0');
            for (char &c : bytes)
                c = char(QRandomGenerator::global()->bounded(256));
            f.write(bytes);
        } else if (kind == u"truncated") {
            QFile f(db);
            QVERIFY(f.resize(f.size() / 2 + 100));
        } else if (kind == u"newer") {
            // As a later version would leave it: its tables, a higher version.
            QSqlDatabase raw = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("newer"));
            raw.setDatabaseName(db);
            QVERIFY(raw.open());
            QVERIFY(QSqlQuery(raw).exec(QStringLiteral("UPDATE musb_meta SET value = '%1' WHERE key = 'schema_version'")
                                            .arg(store::Schema::latest() + 1)));
            raw.close();
            raw = QSqlDatabase();
            QSqlDatabase::removeDatabase(QStringLiteral("newer"));
        } else if (kind == u"unreachable") {
            db = QStringLiteral("postgresql://musb:topsecret@127.0.0.1:1/musb");
        } else if (kind == u"password") {
            STORETEST_REQUIRE_POSTGRES(m_pg);
            QUrl url(m_pg.baseUrl());
            url.setPassword(QStringLiteral("topsecret"));
            db = url.toString();
        }
        const QByteArray before = storetest::fileHash(db);
        const QList<QStringList> commands{
            {"db", "list", "--db", db},
            {"db", "init", "--db", db},
            {"db", "import", "--db", db, musbtest::defaultHome(), "--replace"},
            {"db", "export", "--db", db, "--home", m_name, "--output", m_dir.filePath(QStringLiteral("never.json"))},
            {"detect", "--db", db, "--home", m_name, "r01@dining@08:00"},
            {"learn", "--db", db, "--home", m_name, "--date", today(-1)},
            {"plan", "--db", db, "--home", m_name, "--find", "r01", "--at", "13:30", "--deadline", "14:00"},
        };
        for (const QStringList &command : commands) {
            if (kind == u"missing" && command[1] == u"init")
                continue; // init and import create a missing database: that is what they are for
            if (kind == u"missing" && command[1] == u"import")
                continue;
            const musbtest::Run run = cli(command);
            QVERIFY2(run.exitCode == 1, qPrintable(command.join(u' ') + QStringLiteral(" exited %1").arg(run.exitCode)));
            QVERIFY2(stderrOf(run).contains(message), qPrintable(command.join(u' ') + QStringLiteral(": ") + stderrOf(run)));
            QCOMPARE(storetest::fileHash(db), before);
            // Every message names the database without its password (SPEC §8).
            QVERIFY2(!stderrOf(run).contains(u"topsecret"), qPrintable(stderrOf(run)));
        }
        QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("never.json"))));
    }

    // SPEC §14: each level's map lives with the home as musb.map does — read at import (a map
    // that cannot be read is a warning naming the level, the home imported without it), written
    // at export beside the output under the level's id, and read back from there.
    void eachLevelsMapTravelsWithTheHome_data() { storetest::addBackendRows(); }
    void eachLevelsMapTravelsWithTheHome()
    {
        STORETEST_DATABASE(db);
        QTemporaryDir source, work;
        writeFloorMap(source.path());
        QFile in(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject home = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject musb = home[QStringLiteral("musb")].toObject();
        QJsonArray levels = musb[QStringLiteral("levels")].toArray();
        QJsonObject ground = levels[0].toObject(), second = levels[2].toObject();
        ground[QStringLiteral("map")] = QStringLiteral("maps/floor.yaml");
        second[QStringLiteral("map")] = QStringLiteral("maps/gone.yaml");
        levels[0] = ground;
        levels[2] = second;
        musb[QStringLiteral("levels")] = levels;
        home[QStringLiteral("musb")] = musb;
        const QString file = source.filePath(QStringLiteral("building.json"));
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(home).toJson());
        out.close();
        const QString name = musb[QStringLiteral("name")].toString();

        musbtest::Run run = cli({"db", "import", "--db", db, file});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY2(run.err.contains("L2") && run.err.contains("gone.yaml") && run.err.contains("imported without that map"),
                 run.err.constData());
        QCOMPARE(store::Store(db).loadHome(name).document.levelMaps.keys(), QList<QString>{QStringLiteral("L0")});

        const QString output = work.filePath(QStringLiteral("b.json"));
        run = cli({"db", "export", "--db", db, "--home", name, "--output", output});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY2(run.out.contains("and 1 level map"), run.out.constData());
        QVERIFY2(run.err.contains("gone.yaml") && run.err.contains("L2"), run.err.constData()); // no copy: named as it is
        QCOMPARE(filesUnder(work.path()), QStringList({"b.L0.map.pgm", "b.L0.map.yaml", "b.json"}));
        QCOMPARE(storetest::fileHash(work.filePath(QStringLiteral("b.L0.map.pgm"))),
                 storetest::fileHash(source.filePath(QStringLiteral("maps/floor.pgm"))));
        const doc::LoadResult exported = doc::loadHomeFile(output);
        QVERIFY(exported.ok());
        QCOMPARE(QString::fromStdString(exported.document->home.levels[0].map), QStringLiteral("b.L0.map.yaml"));
        QCOMPARE(QString::fromStdString(exported.document->home.levels[2].map), QStringLiteral("maps/gone.yaml"));
        const doc::NavMapResult drawn = doc::loadLevelUnderlay(*exported.document, 0, output);
        QVERIFY2(drawn.map, qPrintable(drawn.error));
        QCOMPARE(drawn.map->worldBounds(), QRectF(-2, -1, 10, 7.5));
    }

    // Issue 17: the map lives with the home. Export writes it beside the output under a name of
    // its own (never outside the chosen folder, never an old copy), and import reads it back.
    void theMapTravelsWithTheHome_data() { storetest::addBackendRows(); }
    void theMapTravelsWithTheHome()
    {
        STORETEST_DATABASE(db);
        QTemporaryDir source, work;
        writeFloorMap(source.path());
        // An absolute musb.map as an older studio stored it, and the relative one of SPEC §9.
        for (const QString &mapPath : {source.filePath(QStringLiteral("maps/floor.yaml")), QStringLiteral("maps/floor.yaml")}) {
            const QString file = homeWithMap(source.path(), mapPath);
            const QStringList sourceFiles = filesUnder(source.path());
            musbtest::Run run = cli({"db", "import", "--db", db, file, "--replace"});
            QVERIFY2(run.exitCode == 0, run.err.constData());
            QVERIFY2(run.out.contains("with its map"), run.out.constData());

            const QString folder = work.filePath(QStringLiteral("fresh%1").arg(++m_count)); // empty
            QVERIFY(QDir().mkpath(folder)); // an output's folder must exist, as for every command
            const QString output = folder + QStringLiteral("/a.json");
            run = cli({"db", "export", "--db", db, "--home", m_name, "--output", output});
            QVERIFY2(run.exitCode == 0, run.err.constData());
            QVERIFY2(run.out.contains("with its map"), run.out.constData());
            QCOMPARE(filesUnder(folder), QStringList({"a.json", "a.map.pgm", "a.map.yaml"}));
            for (const QString &written : filesUnder(work.path()))
                QVERIFY2(written.startsWith(u"fresh"), qPrintable(written)); // only inside the chosen folders
            QCOMPARE(filesUnder(source.path()), sourceFiles); // nothing written where the map came from
            QCOMPARE(storetest::fileHash(folder + QStringLiteral("/a.map.pgm")),
                     storetest::fileHash(source.filePath(QStringLiteral("maps/floor.pgm"))));
            const doc::LoadResult exported = doc::loadHomeFile(output);
            QVERIFY(exported.ok());
            QCOMPARE(exported.document->mapPath, QStringLiteral("a.map.yaml"));

            // Importing that folder gives the same home and map.
            STORETEST_DATABASE(copy);
            run = cli({"db", "import", "--db", copy, output});
            QVERIFY2(run.exitCode == 0 && run.out.contains("with its map"), run.err.constData());
            const store::StoredHome first = store::Store(db).loadHome(m_name);
            store::StoredHome second = store::Store(copy).loadHome(m_name);
            QVERIFY(first.document.map && second.document.map);
            QCOMPARE(second.document.map->image, first.document.map->image);
            QCOMPARE(second.document.map->yaml, QByteArray(first.document.map->yaml).replace("floor.pgm", "a.map.pgm"));
            second.document.mapPath = first.document.mapPath;
            QCOMPARE(storetest::difference(first.document, second.document), QString());
            const doc::NavMapResult a = doc::loadUnderlay(first.document, {}), b = doc::loadUnderlay(second.document, {});
            QVERIFY(a.map && b.map);
            QCOMPARE(b.map->worldBounds(), a.map->worldBounds());
            QCOMPARE(a.map->worldBounds(), QRectF(-2, -1, 10, 7.5));

            // Exported again over the first export: the new copy, never the old one.
            QFile stale(folder + QStringLiteral("/a.map.pgm"));
            QVERIFY(stale.open(QIODevice::WriteOnly));
            stale.write("an old copy");
            stale.close();
            QCOMPARE(cli({"db", "export", "--db", db, "--home", m_name, "--output", output}).exitCode, 0);
            QCOMPARE(storetest::fileHash(folder + QStringLiteral("/a.map.pgm")),
                     storetest::fileHash(source.filePath(QStringLiteral("maps/floor.pgm"))));
        }
    }

    // Issue 17: a missing or invalid map is a warning naming the file and why, in `musb validate`
    // and in `db import` (which then does not claim the map), and for the stored home too.
    void aBrokenMapIsAWarningEverywhere_data()
    {
        QTest::addColumn<QByteArray>("yaml");
        QTest::addColumn<QByteArray>("image");
        QTest::addColumn<QString>("names");
        QTest::addColumn<QString>("why");
        const QByteArray yaml = "image: floor.pgm\nresolution: 0.05\norigin: [-2.0, -1.0, 0.0]\n";
        QTest::newRow("missing") << QByteArray() << QByteArray() << "floor.yaml" << "cannot be read";
        QTest::newRow("invalid") << QByteArray("image: floor.pgm\nresolution: -1\norigin: [0, 0, 0]\n") << QByteArray()
                                 << "floor.yaml" << "resolution";
        QTest::newRow("image missing") << yaml << QByteArray() << "floor.pgm" << "cannot be read";
        QTest::newRow("broken pgm") << yaml << QByteArray("P5\n200 150\n255\n").append(500, char(254)) << "floor.pgm"
                                    << "cannot be read";
        QTest::newRow("broken png") << QByteArray(yaml).replace("floor.pgm", "floor.png")
                                    << QByteArray("\x89PNG\r\n\x1a\n").append(100, 'x') << "floor.png" << "cannot be read";
    }
    void aBrokenMapIsAWarningEverywhere()
    {
        STORETEST_SQLITE_HALF();
        QFETCH(QByteArray, yaml);
        QFETCH(QByteArray, image);
        QFETCH(QString, names);
        QFETCH(QString, why);
        QTemporaryDir dir;
        QDir().mkpath(dir.filePath(QStringLiteral("maps")));
        if (!yaml.isEmpty()) {
            QFile f(dir.filePath(QStringLiteral("maps/floor.yaml")));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(yaml);
        }
        if (!image.isEmpty()) {
            QFile f(dir.filePath(yaml.contains("floor.png") ? QStringLiteral("maps/floor.png") : QStringLiteral("maps/floor.pgm")));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(image);
        }
        const QString file = homeWithMap(dir.path(), QStringLiteral("maps/floor.yaml"));
        const QStringList before = filesUnder(dir.path());
        musbtest::Run run = cli({"validate", file});
        QCOMPARE(run.exitCode, 0); // a warning: the home itself is fine
        QVERIFY2(stderrOf(run).contains(u"warning:") && stderrOf(run).contains(u"musb.map")
                     && stderrOf(run).contains(names) && stderrOf(run).contains(why),
                 run.err.constData());
        run = cli({"validate", file, "--json"});
        bool listed = false;
        for (const QJsonValue &w : run.json()[QStringLiteral("warnings")].toArray())
            listed = listed || w[QStringLiteral("feature")].toString() == u"musb.map";
        QVERIFY(listed);

        const QString db = dir.filePath(QStringLiteral("broken.sqlite"));
        run = cli({"db", "import", "--db", db, file});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY2(stderrOf(run).contains(names) && stderrOf(run).contains(why)
                     && stderrOf(run).contains(u"without its map"),
                 run.err.constData());
        QVERIFY2(!run.out.contains("with its map"), run.out.constData());
        QCOMPARE(cli({"db", "import", "--db", db, file, "--replace", "--json"}).json()[QStringLiteral("map")].toBool(), false);
        run = cli({"validate", "--db", db, "--home", m_name});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(stderrOf(run).contains(u"musb.map") && stderrOf(run).contains(u"not stored with the home"), run.err.constData());
        QStringList after = filesUnder(dir.path());
        after.removeIf([](const QString &f) { return f.startsWith(u"broken.sqlite"); });
        QCOMPARE(after, before); // the map's files as they were: nothing lost, nothing written

        // Exported to a fresh folder: the home names its map as it is, with a warning; no map file.
        QTemporaryDir work;
        QVERIFY(QDir(work.path()).mkpath(QStringLiteral("fresh")));
        run = cli({"db", "export", "--db", db, "--home", m_name, "--output", work.filePath(QStringLiteral("fresh/x.json"))});
        QVERIFY2(run.exitCode == 0 && stderrOf(run).contains(u"holds no copy of the map maps/floor.yaml"), run.err.constData());
        QVERIFY2(!run.out.contains("with its map"), run.out.constData());
        QCOMPARE(filesUnder(work.path()), QStringList{QStringLiteral("fresh/x.json")});
    }

    // Issue 17: a yaml whose image lies outside its folder, named from a home outside the map's
    // folder: stored whole, and exported only inside the chosen folder under names of its own.
    void aMapPointingOutsideIsExportedInside()
    {
        STORETEST_SQLITE_HALF();
        QTemporaryDir source, work;
        writeFloorMap(source.path());
        QDir(source.path()).mkpath(QStringLiteral("images"));
        QVERIFY(QFile::rename(source.filePath(QStringLiteral("maps/floor.pgm")), source.filePath(QStringLiteral("images/floor.pgm"))));
        QFile yaml(source.filePath(QStringLiteral("maps/floor.yaml")));
        QVERIFY(yaml.open(QIODevice::ReadOnly));
        const QByteArray outside = yaml.readAll().replace("image: floor.pgm", "image: ../images/floor.pgm");
        yaml.close();
        QVERIFY(yaml.open(QIODevice::WriteOnly | QIODevice::Truncate));
        yaml.write(outside);
        yaml.close();
        QDir(source.path()).mkpath(QStringLiteral("homes"));
        const QString file = homeWithMap(source.filePath(QStringLiteral("homes")), QStringLiteral("../maps/floor.yaml"));
        const QStringList sourceFiles = filesUnder(source.path());

        musbtest::Run run = cli({"validate", file});
        QVERIFY2(run.exitCode == 0 && !stderrOf(run).contains(u"musb.map"), run.err.constData());
        const QString db = work.filePath(QStringLiteral("homes.sqlite"));
        run = cli({"db", "import", "--db", db, file});
        QVERIFY2(run.exitCode == 0 && run.out.contains("with its map"), run.err.constData());
        const std::optional<store::MapUnderlay> stored = store::Store(db).mapUnderlay(m_name);
        QVERIFY(stored);
        QCOMPARE(stored->yaml, outside); // byte for byte
        QCOMPARE(stored->imageName, QStringLiteral("../images/floor.pgm"));

        const QString output = work.filePath(QStringLiteral("out/a.json"));
        QVERIFY(QDir(work.path()).mkpath(QStringLiteral("out")));
        run = cli({"db", "export", "--db", db, "--home", m_name, "--output", output});
        QVERIFY2(run.exitCode == 0 && run.out.contains("with its map"), run.err.constData());
        QStringList exported = filesUnder(work.path());
        exported.removeIf([](const QString &f) { return f.startsWith(u"homes.sqlite"); });
        QCOMPARE(exported, QStringList({"out/a.json", "out/a.map.pgm", "out/a.map.yaml"}));
        QCOMPARE(filesUnder(source.path()), sourceFiles);
        QFile written(work.filePath(QStringLiteral("out/a.map.yaml")));
        QVERIFY(written.open(QIODevice::ReadOnly));
        QCOMPARE(written.readAll(), QByteArray(outside).replace("../images/floor.pgm", "a.map.pgm"));
        run = cli({"validate", output});
        QVERIFY2(run.exitCode == 0 && !stderrOf(run).contains(u"musb.map"), run.err.constData());
    }

    void usageErrors()
    {
        STORETEST_SQLITE_HALF();
        const QString db = m_dir.filePath(QStringLiteral("usage.sqlite"));
        importDefault(db);
        QCOMPARE(cli({"db"}).exitCode, 2);
        QCOMPARE(cli({"db", "vacuum", "--db", db}).exitCode, 2);
        QCOMPARE(cli({"db", "--help"}).exitCode, 0);
        QCOMPARE(cli({"db", "export", "--db", db, "--output", "x.json"}).exitCode, 2); // no --home
        QCOMPARE(cli({"db", "import", "--db", db}).exitCode, 2);                     // no FILE
        QCOMPARE(cli({"db", "forget", "--db", db, "--home", m_name}).exitCode, 2);    // no RESIDENT
        QCOMPARE(cli({"detect", "--db", db, "--home", m_name}).exitCode, 2);
        QCOMPARE(cli({"detect", "--db", db, "--home", m_name, "r01@dining"}).exitCode, 2);
        QCOMPARE(cli({"detect", "--db", db, "--home", m_name, "r01@dining@25:00"}).exitCode, 2);
        QCOMPARE(cli({"learn", "--db", db, "--home", m_name}).exitCode, 2); // no --date
        const musbtest::Run unknown = cli({"detect", "--db", db, "--home", m_name, "r99@attic@10:00"});
        QCOMPARE(unknown.exitCode, 1);
        QVERIFY(stderrOf(unknown).contains(u"unknown resident 'r99'") && stderrOf(unknown).contains(u"unknown region 'attic'"));
        QCOMPARE(cli({"db", "list", "--db", db, "--home", m_name}).exitCode, 2); // list takes no --home
        const musbtest::Run noHome = cli({"plan", "--db", db, "--home", "Nowhere", "--find", "r01", "--at", "13:30",
                                           "--deadline", "14:00"});
        QCOMPARE(noHome.exitCode, 1);
        QVERIFY2(stderrOf(noHome).contains(u"no home \"Nowhere\"") && stderrOf(noHome).contains(m_name), noHome.err.constData());
    }

    void theUsersDatabaseIsCreatedAndSeededOnFirstUse()
    {
        STORETEST_SQLITE_HALF();
        const QString path = m_dir.filePath(QStringLiteral("data/musb-studio/musb.sqlite"));
        QVERIFY(!QFile::exists(path));
        const musbtest::Run run = cli({"db", "list", "--json"});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json()[QStringLiteral("database")].toString(), path);
        const QJsonArray homes = run.json()[QStringLiteral("homes")].toArray();
        QCOMPARE(homes.size(), 1);
        QCOMPARE(homes[0][QStringLiteral("name")].toString(), m_name);
        // Not seeded twice.
        QCOMPARE(cli({"db", "list", "--json"}).json()[QStringLiteral("homes")].toArray().size(), 1);
    }
};

STORETEST_MAIN(TestDbCommand)
#include "tst_dbcommand.moc"
