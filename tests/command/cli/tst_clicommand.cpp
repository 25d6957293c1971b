// The `musb` dispatcher and the shared argument handling: help, version, exit codes of SPEC §10.

#include "../musbprocess.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>
#include <QTest>

using namespace musbtest;

namespace {

/// Runs the row's arguments: musb must exit with exitCode and name the row's `mentioned` in its
/// message; with quiet, it must also print nothing on stdout.
void checkRefused(int exitCode, bool quiet)
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentioned);
    const Run run = runMusb(arguments);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY2(run.err.contains(mentioned.toUtf8()), run.err.constData());
    if (quiet)
        QVERIFY(run.out.isEmpty());
}

} // namespace

class TestCliCommand : public QObject
{
    Q_OBJECT

private slots:
    void help();
    void version();
    void subcommandHelp_data();
    void subcommandHelp();
    void unknownCommand();
    void noArguments();
    void usageErrors_data();
    void usageErrors();
    void inputErrors_data();
    void inputErrors();
    void absentResident();
    void newcomerFaults();
    void robotSimOpenToOthersWarns();
    void databaseNotYet();
};

void TestCliCommand::help()
{
    const Run run = runMusb({QStringLiteral("--help")});
    QCOMPARE(run.exitCode, 0);
    for (const char *name : {"validate", "plan", "inspect", "bench"})
        QVERIFY2(run.out.contains(name), name);
}

void TestCliCommand::version()
{
    const Run run = runMusb({QStringLiteral("--version")});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.startsWith("musb "));
}

void TestCliCommand::subcommandHelp_data()
{
    QTest::addColumn<QString>("command");
    QTest::addColumn<QString>("option");
    QTest::newRow("plan") << "plan" << "--find";
    QTest::newRow("inspect") << "inspect" << "--component";
    QTest::newRow("bench") << "bench" << "--horizon";
    QTest::newRow("validate") << "validate" << "--json";
}

void TestCliCommand::subcommandHelp()
{
    QFETCH(QString, command);
    QFETCH(QString, option);
    const Run viaHelp = runMusb({QStringLiteral("help"), command});
    QCOMPARE(viaHelp.exitCode, 0);
    QVERIFY(viaHelp.out.contains(option.toUtf8()));
    const Run viaFlag = runMusb({command, QStringLiteral("--help")});
    QCOMPARE(viaFlag.exitCode, 0);
    QCOMPARE(viaFlag.out, viaHelp.out);
}

void TestCliCommand::unknownCommand()
{
    const Run run = runMusb({QStringLiteral("frobnicate")});
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.err.contains("frobnicate"));
    QVERIFY(run.err.contains("plan")); // the list of commands
    QCOMPARE(runMusb({QStringLiteral("help"), QStringLiteral("frobnicate")}).exitCode, 2);
}

void TestCliCommand::noArguments()
{
    const Run run = runMusb({});
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.err.contains("Usage"));
}

// Every row is a plan over the default home with one thing wrong with its usage (exit 2).
void TestCliCommand::usageErrors_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentioned");
    const QString r = defaultHomeJson()[QStringLiteral("residents")].toArray().at(0)[QStringLiteral("id")].toString();
    const QStringList base{QStringLiteral("plan"), defaultHome(), QStringLiteral("--date"), QStringLiteral("2024-05-06")};
    QTest::newRow("unknown option") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "14:30", "--bogus"} << "bogus";
    QTest::newRow("at 25:00") << base + QStringList{"--find", r, "--at", "25:00", "--deadline", "14:30"} << "25:00";
    QTest::newRow("at 13:75") << base + QStringList{"--find", r, "--at", "13:75", "--deadline", "14:30"} << "13:75";
    QTest::newRow("deadline soon") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "soon"} << "soon";
    QTest::newRow("deadline +x") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "+x"} << "+x";
    QTest::newRow("missing find") << base + QStringList{"--at", "13:30", "--deadline", "14:30"} << "--find";
    QTest::newRow("missing at") << base + QStringList{"--find", r, "--deadline", "14:30"} << "--at";
    QTest::newRow("missing value") << base + QStringList{"--find", r, "--deadline", "14:30", "--at"} << "--at";
    QTest::newRow("bad date") << QStringList{"plan", defaultHome(), "--date", "2024-02-30", "--find", r, "--at", "13:30", "--deadline", "14:30"} << "2024-02-30";
    QTest::newRow("bad seen") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "14:30", "--seen", "r01-games"} << "r01-games";
    QTest::newRow("bad h-drives") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "14:30", "--h-drives", "maybe"} << "maybe";
    QTest::newRow("no home") << QStringList{"plan", "--find", r, "--at", "13:30", "--deadline", "14:30"} << "HOME";
    QTest::newRow("two homes") << base + QStringList{defaultHome(), "--find", r, "--at", "13:30", "--deadline", "14:30"} << "unexpected";
    QTest::newRow("bench k") << QStringList{"bench", defaultHome(), "--k", "1,x"} << "x";
    QTest::newRow("bench repeat") << QStringList{"bench", defaultHome(), "--repeat", "two"} << "two";
    QTest::newRow("inspect component") << QStringList{"inspect", defaultHome(), "--resident", r, "--at", "14:00", "--component", "mood"} << "mood";
}

void TestCliCommand::usageErrors()
{
    checkRefused(2, true);
}

// Arguments that parse but do not hold (exit 1), each named in the message.
void TestCliCommand::inputErrors_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentioned");
    const QString r = defaultHomeJson()[QStringLiteral("residents")].toArray().at(0)[QStringLiteral("id")].toString();
    const QStringList base{QStringLiteral("plan"), defaultHome(), QStringLiteral("--date"), QStringLiteral("2024-05-06")};
    QTest::newRow("unknown resident") << base + QStringList{"--find", r + ",r999", "--at", "13:30", "--deadline", "14:30"} << "r999";
    QTest::newRow("unknown region") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "14:30", "--from", "nowhere"} << "nowhere";
    QTest::newRow("deadline before start") << base + QStringList{"--find", r, "--at", "14:00", "--deadline", "13:00"} << "deadline";
    QTest::newRow("deadline at start") << base + QStringList{"--find", r, "--at", "14:00", "--deadline", "+0"} << "deadline";
    QTest::newRow("deadline after midnight") << base + QStringList{"--find", r, "--at", "23:30", "--deadline", "+60"} << "24:00";
    // The same mistake written as a time: the same fault, the same exit code.
    QTest::newRow("deadline 24:30") << base + QStringList{"--find", r, "--at", "23:30", "--deadline", "24:30"} << "24:00";
    QTest::newRow("seen unknown resident") << base + QStringList{"--find", r, "--at", "13:30", "--deadline", "14:30", "--seen", "r999@x@13:00"} << "r999";
    QTest::newRow("named twice") << base + QStringList{"--find", r + "," + r, "--at", "13:30", "--deadline", "14:30"} << r;
    QTest::newRow("missing file") << QStringList{"plan", "/nonexistent/home.json", "--find", r, "--at", "13:30", "--deadline", "14:30"} << "/nonexistent/home.json";
    QTest::newRow("inspect unknown resident") << QStringList{"inspect", defaultHome(), "--resident", "r999", "--at", "14:00", "--component", "combined"} << "r999";
}

void TestCliCommand::inputErrors()
{
    checkRefused(1, false);
}

void TestCliCommand::newcomerFaults()
{
    // Help of a subcommand in UTF-8, not read as Latin-1 ("FILE…", not "FILEâ¦").
    const Run importHelp = runMusb({"schedule", "import", "--help"});
    QCOMPARE(importHelp.exitCode, 0);
    QVERIFY2(importHelp.out.contains("FILE\xe2\x80\xa6") && !importHelp.out.contains("\xc3\xa2"),
             importHelp.out.left(200).constData());
    // "musb help db import" is db import's help, not db's.
    const Run help = runMusb({"help", "db", "import"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY2(help.out.contains("--replace"), help.out.constData());
    QCOMPARE(help.out, runMusb({"db", "import", "--help"}).out);

    QTemporaryDir dir;
    // validate names the file on every fault line.
    const QString broken = writeFile(dir, QStringLiteral("broken.json"), "{\"type\": \"FeatureCollection\"}");
    const Run validate = runMusb({"validate", broken});
    QCOMPARE(validate.exitCode, 1);
    QVERIFY2(validate.err.startsWith((broken + QStringLiteral(": error: ")).toUtf8()), validate.err.constData());

    // A name that exists needs --replace, and the message says so.
    const QString db = dir.filePath(QStringLiteral("homes.sqlite"));
    QCOMPARE(runMusb({"db", "import", "--db", db, defaultHome()}).exitCode, 0);
    const Run again = runMusb({"db", "import", "--db", db, defaultHome()});
    QCOMPARE(again.exitCode, 1);
    QVERIFY2(again.err.contains("--replace"), again.err.constData());

    // Outputs are checked before the work: nothing is run, no folder is made.
    const Run experiment = runMusb({"experiment", defaultHome(), "--runs", "1", "--csv", "/nonexistent/x.csv"});
    QCOMPARE(experiment.exitCode, 1);
    QVERIFY2(experiment.err.contains("/nonexistent/x.csv") && experiment.out.isEmpty(), experiment.err.constData());
    const QString deeper = dir.filePath(QStringLiteral("missing/deeper/x.json"));
    const Run exported = runMusb({"db", "export", "--db", db, "--home", defaultHomeJson()[QStringLiteral("musb")]
                                  [QStringLiteral("name")].toString(), "--output", deeper});
    QCOMPARE(exported.exitCode, 1);
    QVERIFY2(exported.err.contains("does not exist"), exported.err.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("missing"))));
    const Run image = runMusb({"plan", defaultHome(), "--find", "r01", "--at", "13:30", "--deadline", "+30",
                               "--png", dir.path()});
    QCOMPARE(image.exitCode, 1);
    QVERIFY2(image.err.contains("folder"), image.err.constData());
}

void TestCliCommand::robotSimOpenToOthersWarns()
{
    // Listening where other machines reach it and no token asked for: said at once; on the
    // loopback, nothing to say.
    for (const char *listen : {"0.0.0.0:0", "127.0.0.1:0"}) {
        QProcess sim;
        sim.start(musbBinary(), {QStringLiteral("robot-sim"), defaultHome(), QStringLiteral("--listen"), QLatin1String(listen)});
        QVERIFY(sim.waitForStarted(10000));
        QByteArray out;
        for (int i = 0; i < 100 && !out.contains("listening"); ++i)
            if (sim.waitForReadyRead(200))
                out += sim.readAllStandardOutput();
        QVERIFY2(out.contains("listening"), out.constData());
        sim.kill();
        sim.waitForFinished(5000);
        const QByteArray err = sim.readAllStandardError();
        QCOMPARE(err.contains("without a token"), QByteArray(listen).startsWith("0.0.0.0"));
    }
}

void TestCliCommand::absentResident()
{
    QJsonObject home = defaultHomeJson();
    QJsonArray residents = home[QStringLiteral("residents")].toArray();
    QJsonObject first = residents.at(0).toObject();
    first[QStringLiteral("absent")] = QJsonArray{QJsonObject{{"from", "2024-05-01"}, {"to", "2024-05-10"}, {"reason", "hospital"}}};
    residents[0] = first;
    home[QStringLiteral("residents")] = residents;
    QTemporaryDir dir;
    const QString path = writeHome(dir, QStringLiteral("absent.json"), home);
    const QString id = first[QStringLiteral("id")].toString();
    const QStringList query{"--find", id, "--at", "13:30", "--deadline", "14:30"};
    const Run absent = runMusb(QStringList{"plan", path, "--date", "2024-05-06"} + query);
    QCOMPARE(absent.exitCode, 1);
    QVERIFY2(absent.err.contains(id.toUtf8()), absent.err.constData());
    QVERIFY(absent.err.contains("absent"));
    // The day after the absence, the same query is fine.
    QCOMPARE(runMusb(QStringList{"plan", path, "--date", "2024-05-11"} + query).exitCode, 0);
}

void TestCliCommand::databaseNotYet()
{
    const Run run = runMusb({"validate", "--db", "/tmp/none.sqlite", "--home", "x"});
    QVERIFY(run.exitCode == 0 || run.exitCode == 1);
    const Run half = runMusb({"plan", "--db", "/tmp/none.sqlite", "--find", "r01", "--at", "13:30", "--deadline", "14:30"});
    QCOMPARE(half.exitCode, 2); // --db without --home
}

QTEST_GUILESS_MAIN(TestCliCommand)
#include "tst_clicommand.moc"
