// `musb bench`: the JSON shape of SPEC §10 and the cells asked for.

#include "../musbprocess.h"

#include <QJsonArray>
#include <QTest>

using namespace musbtest;

class TestBenchCommand : public QObject
{
    Q_OBJECT

private slots:
    void json();
    void grid();
    void humanForm();
};

void TestBenchCommand::json()
{
    const Run run = runMusb({"bench", defaultHome(), "--k", "1", "--horizon", "10", "--repeat", "2", "--json"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.isJson());
    const QJsonObject json = run.json();
    QVERIFY(json[QStringLiteral("precompute_ms")].toDouble(-1) > 0);
    const QJsonArray plans = json[QStringLiteral("plans")].toArray();
    QCOMPARE(plans.size(), 1);
    QCOMPARE(plans[0][QStringLiteral("k")].toInt(), 1);
    QCOMPARE(plans[0][QStringLiteral("horizon_min")].toInt(), 10);
    QVERIFY(plans[0][QStringLiteral("median_ms")].toDouble(-1) > 0);
    QCOMPARE(plans[0][QStringLiteral("repeats")].toInt(), 2);
}

void TestBenchCommand::grid()
{
    const Run run = runMusb({"bench", defaultHome(), "--k", "1,3", "--horizon", "5,10,15", "--repeat", "1", "--json"});
    QCOMPARE(run.exitCode, 0);
    const QJsonArray plans = run.json()[QStringLiteral("plans")].toArray();
    QCOMPARE(plans.size(), 6);
    QSet<QPair<int, int>> cells;
    for (const QJsonValue &p : plans)
        cells.insert({p[QStringLiteral("k")].toInt(), p[QStringLiteral("horizon_min")].toInt()});
    for (int k : {1, 3})
        for (int h : {5, 10, 15})
            QVERIFY(cells.contains({k, h}));
}

void TestBenchCommand::humanForm()
{
    const Run run = runMusb({"bench", defaultHome(), "--k", "1", "--horizon", "10", "--repeat", "1"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("40.51 s")); // the paper's figure beside ours
    QVERIFY(run.out.contains("10 min"));
}

QTEST_GUILESS_MAIN(TestBenchCommand)
#include "tst_benchcommand.moc"
