// `musb experiment` over the default home with a small grid (SPEC §7, §10): the CSV's columns and
// rows, the JSON's shape and its agreement with the CSV, the chart, and the same output for one and
// two threads.

#include "../musbprocess.h"

#include <QImage>
#include <QJsonArray>
#include <QSet>
#include <QTest>

#include <cmath>

using namespace musbtest;

namespace {

const QStringList kStrategies{QStringLiteral("musb"), QStringLiteral("wiw"), QStringLiteral("random")};

/// The small grid: 3 strategies × N = 5 × deadlines 10, 20 × 2 runs = 12 runs.
QStringList grid(const QString &threads)
{
    return {QStringLiteral("experiment"), defaultHome(), QStringLiteral("--runs"), QStringLiteral("2"),
            QStringLiteral("--n"), QStringLiteral("5"), QStringLiteral("--deadlines"), QStringLiteral("10,20"),
            QStringLiteral("--strategies"), kStrategies.join(u','), QStringLiteral("--seed"), QStringLiteral("3"),
            QStringLiteral("--date"), QStringLiteral("2024-05-06"), QStringLiteral("--threads"), threads};
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// The JSON without the fields that are allowed to differ between runs (timings).
QJsonObject withoutTimings(QJsonObject o)
{
    for (const char *key : {"precompute_ms", "mean_plan_ms", "seconds", "timing"})
        o.remove(QLatin1String(key));
    return o;
}

} // namespace

class TestExperimentCommand : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void csvColumnsAndRows();
    void jsonAgreesWithCsv();
    void sameOutputForOneAndTwoThreads();
    void chart();
    void badArguments_data();
    void badArguments();

private:
    QTemporaryDir m_dir;
    Run m_one;
    Run m_two;
    QByteArray m_csvOne;
    QByteArray m_csvTwo;
};

void TestExperimentCommand::initTestCase()
{
    QVERIFY(QFile::exists(musbBinary()));
    QVERIFY(QFile::exists(defaultHome()));
    QVERIFY(m_dir.isValid());
    const QString csv1 = m_dir.filePath(QStringLiteral("one.csv"));
    const QString csv2 = m_dir.filePath(QStringLiteral("two.csv"));
    m_one = runMusb(grid(QStringLiteral("1")) + QStringList{QStringLiteral("--csv"), csv1, QStringLiteral("--json")});
    m_two = runMusb(grid(QStringLiteral("2")) + QStringList{QStringLiteral("--csv"), csv2, QStringLiteral("--json"),
                                                         QStringLiteral("--png"), m_dir.filePath(QStringLiteral("chart.png"))});
    QCOMPARE(m_one.exitCode, 0);
    QCOMPARE(m_two.exitCode, 0);
    QVERIFY(m_one.isJson());
    m_csvOne = readAll(csv1);
    m_csvTwo = readAll(csv2);
    QVERIFY(!m_csvOne.isEmpty());
    QVERIFY(m_one.err.contains("12/12 runs")); // the progress line
}

void TestExperimentCommand::csvColumnsAndRows()
{
    const QList<QByteArray> lines = m_csvOne.trimmed().split('\n');
    QCOMPARE(lines.first(), QByteArray("strategy,n,deadline_min,run,seed,found,success_rate,mean_search_time_min,visited_regions,"
                                       "censored_time_min"));
    QCOMPARE(lines.size(), 1 + 12);
    QSet<QString> keys;
    QHash<QString, QByteArray> seedOf; // the same draws for every strategy: the seed of (n, deadline, run)
    for (int i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> f = lines[i].split(',');
        QCOMPARE(f.size(), 10);
        QVERIFY(kStrategies.contains(QString::fromLatin1(f[0])));
        QCOMPARE(f[1], QByteArray("5"));
        QVERIFY(f[2] == "10" || f[2] == "20");
        QVERIFY(f[3] == "0" || f[3] == "1");
        const int found = f[5].toInt();
        QVERIFY(found >= 0 && found <= 5);
        QVERIFY(std::abs(f[6].toDouble() - found / 5.0) < 1e-4);
        QCOMPARE(f[7].isEmpty(), found == 0);
        if (found > 0)
            QVERIFY(f[7].toDouble() >= 0 && f[7].toDouble() <= f[2].toDouble() + 1e-9);
        bool ok = false;
        QVERIFY(f[8].toInt(&ok) >= 0 && ok);
        // SPEC §13: the censored time lies between the found ones' mean share and the deadline.
        const double censored = f[9].toDouble(&ok);
        QVERIFY(ok && censored >= 0 && censored <= f[2].toDouble() + 1e-9);
        if (found == 5)
            QVERIFY(std::abs(censored - f[7].toDouble()) < 2e-3);
        keys.insert(QString::fromLatin1(f[0] + '/' + f[2] + '/' + f[3]));
        const QString run = QString::fromLatin1(f[2] + '/' + f[3]);
        if (seedOf.contains(run))
            QCOMPARE(f[4], seedOf[run]);
        seedOf[run] = f[4];
    }
    QCOMPARE(keys.size(), 12); // every (strategy, deadline, run) once
}

void TestExperimentCommand::jsonAgreesWithCsv()
{
    const QJsonObject json = m_one.json();
    for (const char *key : {"rows", "table2", "precompute_ms", "mean_plan_ms", "seconds", "timing"})
        QVERIFY2(json.contains(QLatin1String(key)), key);
    const QJsonObject timing = json.value(QStringLiteral("timing")).toObject(); // SPEC §13
    for (const QString &strategy : kStrategies) {
        const QJsonObject t = timing.value(strategy).toObject();
        for (const char *key : {"plans", "plan_ms_mean", "plan_ms_p95"})
            QVERIFY2(t.contains(QLatin1String(key)), key);
        QVERIFY(t.value(QStringLiteral("plan_ms_p95")).toDouble(-1) >= 0);
        QCOMPARE(t.value(QStringLiteral("plans")).toInt() > 0, strategy == u"musb");
    }
    // Recompute the cells from the CSV: success rate = mean over runs, visited = mean per run.
    QHash<QString, QList<double>> success, visited;
    const QList<QByteArray> lines = m_csvOne.trimmed().split('\n');
    for (int i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> f = lines[i].split(',');
        const QString cell = QString::fromLatin1(f[0] + '/' + f[2]);
        success[cell] << f[6].toDouble();
        visited[cell] << f[8].toDouble();
    }
    const QJsonArray rows = json.value(QStringLiteral("rows")).toArray();
    QCOMPARE(rows.size(), 6);
    for (const QJsonValue &v : rows) {
        const QJsonObject row = v.toObject();
        for (const char *key : {"strategy", "n", "deadline_min", "runs", "success_rate", "mean_search_time_min", "visited_regions",
                                "censored_time_min"})
            QVERIFY2(row.contains(QLatin1String(key)), key);
        const QString cell = row.value(QStringLiteral("strategy")).toString() + u'/'
                             + QString::number(row.value(QStringLiteral("deadline_min")).toInt());
        QCOMPARE(row.value(QStringLiteral("runs")).toInt(), 2);
        const auto mean = [](const QList<double> &pair) { return (pair[0] + pair[1]) / 2; };
        QVERIFY(std::abs(row.value(QStringLiteral("success_rate")).toDouble() - mean(success[cell])) < 1e-4);
        QVERIFY(std::abs(row.value(QStringLiteral("visited_regions")).toDouble() - mean(visited[cell])) < 1e-9);
    }
    const QJsonArray table2 = json.value(QStringLiteral("table2")).toArray();
    QCOMPARE(table2.size(), 3);
    for (const QJsonValue &v : table2)
        for (const char *key : {"strategy", "n", "mean_search_time_min", "visited_regions"})
            QVERIFY2(v.toObject().contains(QLatin1String(key)), key);
    QVERIFY(json.value(QStringLiteral("precompute_ms")).toDouble() > 0);
}

void TestExperimentCommand::sameOutputForOneAndTwoThreads()
{
    QCOMPARE(m_csvTwo, m_csvOne);
    QCOMPARE(withoutTimings(m_two.json()), withoutTimings(m_one.json()));
}

void TestExperimentCommand::chart()
{
    const QImage image(m_dir.filePath(QStringLiteral("chart.png")));
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= 500);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    QVERIFY(colours.size() > 20); // lines, text and grid, not a blank page
}

void TestExperimentCommand::badArguments_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<int>("exitCode");
    QTest::newRow("unknown strategy") << QStringList{QStringLiteral("--strategies"), QStringLiteral("musb,greedy")} << 2;
    QTest::newRow("no runs") << QStringList{QStringLiteral("--runs"), QStringLiteral("0")} << 2;
    QTest::newRow("n not a number") << QStringList{QStringLiteral("--n"), QStringLiteral("five")} << 2;
    QTest::newRow("more residents than the home has") << QStringList{QStringLiteral("--n"), QStringLiteral("99")} << 1;
    QTest::newRow("deadline after midnight") << QStringList{QStringLiteral("--at"), QStringLiteral("23:30"), QStringLiteral("--deadlines"), QStringLiteral("60")} << 1;
    QTest::newRow("unknown start region") << QStringList{QStringLiteral("--from"), QStringLiteral("moon")} << 1;
}

void TestExperimentCommand::badArguments()
{
    QFETCH(QStringList, extra);
    QFETCH(int, exitCode);
    const Run run = runMusb(QStringList{QStringLiteral("experiment"), defaultHome(), QStringLiteral("--runs"), QStringLiteral("1"),
                                     QStringLiteral("--n"), QStringLiteral("5"), QStringLiteral("--deadlines"), QStringLiteral("10")}
                         + extra);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY(!run.err.isEmpty());
}

QTEST_GUILESS_MAIN(TestExperimentCommand)
#include "tst_experimentcommand.moc"
