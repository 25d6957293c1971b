// `musb simulate` over the default home (SPEC §7, §10): the run's JSON with its trace, actions,
// detections and metrics; the same seed gives the same run; --draw with a CSV row's seed repeats
// that run of `musb experiment`; the PNG of the robot's path.

#include "../musbprocess.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QJsonArray>
#include <QSet>
#include <QTest>

#include <cmath>

using namespace musbtest;

namespace {

QStringList simulate(const QString &strategy, const QString &seed)
{
    return {QStringLiteral("simulate"), defaultHome(), QStringLiteral("--strategy"), strategy,
            QStringLiteral("--find"), QStringLiteral("r01,r06,r12"), QStringLiteral("--at"), QStringLiteral("13:30"),
            QStringLiteral("--deadline"), QStringLiteral("+20"), QStringLiteral("--seed"), seed,
            QStringLiteral("--date"), QStringLiteral("2024-05-06"), QStringLiteral("--json")};
}

QJsonObject withoutTimings(QJsonObject o)
{
    o.remove(QStringLiteral("plan_ms"));
    return o;
}

int seconds(const QString &hhmmss)
{
    const QStringList p = hhmmss.split(u':');
    return p.size() == 3 ? p[0].toInt() * 3600 + p[1].toInt() * 60 + p[2].toInt() : -1;
}

} // namespace

class TestSimulateCommand : public QObject
{
    Q_OBJECT

private slots:
    void shape_data();
    void shape();
    void sameSeedSameRun();
    void repeatsAnExperimentsRun();
    void png();
    void badArguments();
    void aBuildingsTraceNamesLevels();
};

void TestSimulateCommand::shape_data()
{
    QTest::addColumn<QString>("strategy");
    for (const char *s : {"musb", "musb-memory", "wiw", "random"})
        QTest::newRow(s) << QString::fromLatin1(s);
}

void TestSimulateCommand::shape()
{
    QFETCH(QString, strategy);
    const Run run = runMusb(simulate(strategy, QStringLiteral("4")));
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.isJson());
    const QJsonObject json = run.json();
    for (const char *key : {"query", "strategy", "seed", "found", "success_rate", "mean_search_time_min",
                            "visited_regions", "actions", "visits", "detections", "trace"})
        QVERIFY2(json.contains(QLatin1String(key)), key);
    QCOMPARE(json.value(QStringLiteral("strategy")).toString(), strategy);

    const QJsonArray found = json.value(QStringLiteral("found")).toArray();
    const QSet<QString> queried{QStringLiteral("r01"), QStringLiteral("r06"), QStringLiteral("r12")};
    for (const QJsonValue &f : found)
        QVERIFY(queried.contains(f.toObject().value(QStringLiteral("resident")).toString()));
    QVERIFY(std::abs(json.value(QStringLiteral("success_rate")).toDouble() - found.size() / 3.0) < 1e-12);
    QCOMPARE(json.value(QStringLiteral("visited_regions")).toInt(), json.value(QStringLiteral("visits")).toArray().size());

    // A frame every 10 s from 13:30 until the run ends, each with the robot and all 25 residents.
    const QJsonArray trace = json.value(QStringLiteral("trace")).toArray();
    const int end = seconds(json.value(QStringLiteral("end")).toString());
    QCOMPARE(trace.size(), (end - 13 * 3600 - 30 * 60) / 10 + 1);
    int last = -1;
    for (const QJsonValue &v : trace) {
        const QJsonObject frame = v.toObject();
        const int t = seconds(frame.value(QStringLiteral("time")).toString());
        QVERIFY(t > last);
        last = t;
        QVERIFY(frame.value(QStringLiteral("robot")).toObject().contains(QStringLiteral("x")));
        QVERIFY(!frame.value(QStringLiteral("robot")).toObject().contains(QStringLiteral("level"))); // one floor
        QCOMPARE(frame.value(QStringLiteral("residents")).toArray().size(), 25);
    }
    // Actions in order of their start and inside the window.
    int previous = 0;
    for (const QJsonValue &v : json.value(QStringLiteral("actions")).toArray()) {
        const QJsonObject a = v.toObject();
        const int start = seconds(a.value(QStringLiteral("start")).toString());
        QVERIFY(start >= 13 * 3600 + 30 * 60 && start <= end);
        if (a.value(QStringLiteral("action")).toString() != QStringLiteral("interact"))
            QVERIFY(start >= previous);
        if (a.value(QStringLiteral("action")).toString() != QStringLiteral("interact"))
            previous = start;
        QCOMPARE(a.contains(QStringLiteral("to")), a.value(QStringLiteral("action")).toString() == QStringLiteral("drive"));
    }
}

void TestSimulateCommand::sameSeedSameRun()
{
    const Run a = runMusb(simulate(QStringLiteral("wiw"), QStringLiteral("11")));
    const Run b = runMusb(simulate(QStringLiteral("wiw"), QStringLiteral("11")));
    const Run c = runMusb(simulate(QStringLiteral("wiw"), QStringLiteral("12")));
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(withoutTimings(a.json()), withoutTimings(b.json()));
    QVERIFY(a.json().value(QStringLiteral("trace")) != c.json().value(QStringLiteral("trace")));
}

void TestSimulateCommand::repeatsAnExperimentsRun()
{
    // SPEC §7: every run is reproducible from its seed. The CSV's seeds use all 64 bits, and
    // --draw N draws the residents that run looked for: each row comes back, found for found.
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("runs.csv"));
    const Run experiment = runMusb({QStringLiteral("experiment"), defaultHome(), QStringLiteral("--strategies"),
                                    QStringLiteral("musb-belief,wiw"), QStringLiteral("--n"), QStringLiteral("3"),
                                    QStringLiteral("--deadlines"), QStringLiteral("10"), QStringLiteral("--runs"),
                                    QStringLiteral("3"), QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--date"),
                                    QStringLiteral("2024-05-06"), QStringLiteral("--threads"), QStringLiteral("2"),
                                    QStringLiteral("--csv"), csv});
    QCOMPARE(experiment.exitCode, 0);
    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 7);
    bool beyond53 = false;
    for (const QString &line : lines.mid(1)) {
        const QStringList f = line.split(u',');
        const QString seed = f[4];
        beyond53 = beyond53 || seed.toULongLong() > (quint64(1) << 53);
        const Run run = runMusb({QStringLiteral("simulate"), defaultHome(), QStringLiteral("--strategy"), f[0],
                                 QStringLiteral("--draw"), f[1], QStringLiteral("--seed"), seed, QStringLiteral("--at"),
                                 QStringLiteral("13:30"), QStringLiteral("--deadline"), QStringLiteral("+") + f[2],
                                 QStringLiteral("--date"), QStringLiteral("2024-05-06"), QStringLiteral("--trace-step"),
                                 QStringLiteral("0"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        const QJsonObject j = run.json();
        QCOMPARE(j.value(QStringLiteral("query")).toObject().value(QStringLiteral("find")).toArray().size(), f[1].toInt());
        QCOMPARE(j.value(QStringLiteral("found")).toArray().size(), f[5].toInt());
        QCOMPARE(j.value(QStringLiteral("visited_regions")).toInt(), f[8].toInt());
        if (f[5].toInt() > 0)
            QCOMPARE(QString::number(j.value(QStringLiteral("mean_search_time_min")).toDouble(), 'f', 3), f[7]);
        // A seed a double cannot hold is written as its digits.
        const QJsonValue written = j.value(QStringLiteral("seed"));
        QCOMPARE(written.isString() ? written.toString() : QString::number(written.toInteger()), seed);
    }
    QVERIFY(beyond53); // the run seeds cover the whole range, which an int would refuse

    const auto simulateDraw = [](const QStringList &more) {
        return runMusb(QStringList{QStringLiteral("simulate"), defaultHome(), QStringLiteral("--at"), QStringLiteral("13:30"),
                                   QStringLiteral("--deadline"), QStringLiteral("+10"), QStringLiteral("--date"),
                                   QStringLiteral("2024-05-06")} + more);
    };
    QCOMPARE(simulateDraw({QStringLiteral("--draw"), QStringLiteral("2"), QStringLiteral("--find"), QStringLiteral("r01")}).exitCode, 2);
    const Run tooMany = simulateDraw({QStringLiteral("--draw"), QStringLiteral("99")});
    QCOMPARE(tooMany.exitCode, 1);
    QVERIFY2(tooMany.err.contains("cannot draw 99 residents"), tooMany.err.constData());
    const Run tooBig = simulateDraw({QStringLiteral("--draw"), QStringLiteral("2"), QStringLiteral("--seed"),
                                     QStringLiteral("18446744073709551616")});
    QCOMPARE(tooBig.exitCode, 2);
    QVERIFY2(tooBig.err.contains("18446744073709551615"), tooBig.err.constData());
    QCOMPARE(simulateDraw({QStringLiteral("--draw"), QStringLiteral("2"), QStringLiteral("--seed"), QStringLiteral("-1")}).exitCode, 2);
}

void TestSimulateCommand::png()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("run.png"));
    QStringList args = simulate(QStringLiteral("musb"), QStringLiteral("2"));
    args.removeLast(); // no --json: the human form
    const Run run = runMusb(args + QStringList{QStringLiteral("--png"), path});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("Success rate"));
    const QImage image(path);
    QVERIFY(!image.isNull());
    QCOMPARE(image.width(), 1600);
    // The robot's path is drawn in its blue: some pixels are clearly blue.
    int blue = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QColor c = image.pixelColor(x, y);
            blue += c.blue() > 150 && c.red() < 120 && c.green() < 150 ? 1 : 0;
        }
    QVERIFY(blue > 50);
}

void TestSimulateCommand::badArguments()
{
    QStringList args = simulate(QStringLiteral("greedy"), QStringLiteral("1"));
    QCOMPARE(runMusb(args).exitCode, 2);
    args = simulate(QStringLiteral("wiw"), QStringLiteral("1"));
    args[args.indexOf(QStringLiteral("r01,r06,r12"))] = QStringLiteral("r01,nobody");
    QCOMPARE(runMusb(args).exitCode, 1);
}

void TestSimulateCommand::aBuildingsTraceNamesLevels()
{
    // SPEC §14: on a building every point of the trace says which level's frame it is in; the
    // robot leaves the ground floor to find a resident upstairs.
    const Run run = runMusb({"simulate", QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"), "--find", "r25", "--at",
                             "13:30", "--deadline", "+30", "--date", "2024-03-04", "--strategy", "musb-belief", "--seed",
                             "1", "--json"});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QSet<QString> levels;
    for (const QJsonValue &v : run.json().value(QStringLiteral("trace")).toArray()) {
        const QJsonObject robot = v.toObject().value(QStringLiteral("robot")).toObject();
        QVERIFY(robot.contains(QStringLiteral("level")));
        levels.insert(robot.value(QStringLiteral("level")).toString());
        for (const QJsonValue &r : v.toObject().value(QStringLiteral("residents")).toArray())
            QVERIFY(r.toObject().contains(QStringLiteral("level")));
    }
    QVERIFY2(levels.contains(QStringLiteral("L0")) && levels.size() >= 2, qPrintable(QStringList(levels.values()).join(u',')));
}

QTEST_GUILESS_MAIN(TestSimulateCommand)
#include "tst_simulatecommand.moc"
