// `musb db …`, `musb detect`, `musb learn` and `--db DB --home NAME` (SPEC §8, §10), driving the
// real binary: a clear message and exit 1 for every database that cannot be used, nothing overwritten.

#include "../musbprocess.h"
#include "storetestsupport.h"

#include "document/homefile.h"
#include "store/schema.h"
#include "store/store.h"

#include <QDate>
#include <QJsonArray>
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

} // namespace

class TestDbCommand : public QObject
{
    Q_OBJECT

private:
    QString freshDatabase(QString *skipReason)
    {
        QFETCH(QString, backend);
        return storetest::freshDatabase(backend, m_dir, m_count, m_pg, skipReason);
    }

    /// A database holding the default home.
    void importDefault(const QString &db)
    {
        const musbtest::Run run = cli({QStringLiteral("db"), QStringLiteral("import"), QStringLiteral("--db"), db, musbtest::defaultHome()});
        QVERIFY2(run.exitCode == 0, run.err.constData());
    }

    QString m_name;
    QTemporaryDir m_dir;
    storetest::PgServer m_pg;
    int m_count = 0;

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
        run = cli({"learn", "--db", db, "--home", m_name, "--date", today(-1), "--json"});
        QVERIFY2(run.exitCode == 0 && !run.json()[QStringLiteral("learned")].toBool(), run.err.constData());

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
            QVERIFY(QSqlQuery(raw).exec(QStringLiteral("UPDATE musb_meta SET value = '7' WHERE key = 'schema_version'")));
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
