// Numbers that are not numbers through `musb validate` and `musb plan` (issue #8): every one gives
// a clear message and exit 1 (a fault) or 2 (usage), or a correct plan; never a hang or a crash.

#include "../command/musbprocess.h"
#include "limitstesthomes.h"

#include <QTest>

using namespace musbtest;

class TestCommandLimits : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void brokenHomes_data();
    void brokenHomes();
    void times_data();
    void times();
    void fullDayHorizon();

private:
    QString write(const QString &name, const QByteArray &bytes);
    QTemporaryDir m_dir;
};

void TestCommandLimits::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY2(QFileInfo::exists(musbBinary()), qPrintable(musbBinary()));
}

QString TestCommandLimits::write(const QString &name, const QByteArray &bytes)
{
    const QString path = m_dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return {};
    file.write(bytes);
    return path;
}

void TestCommandLimits::brokenHomes_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message"); // a substring of stderr
    const auto broken = [](const Breakage &apply) {
        QJsonObject home = smallHome();
        apply(home);
        return bytes(home);
    };
    QTest::newRow("1e308 coordinates")
        << broken([](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {1e308, 0}, {1e308, 4}, {4, 4}})); })
        << "p1: Region \"p1\" has the corner";
    QTest::newRow("zero-area room") << broken([](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {6, 0}, {8, 0}})); })
                                    << "p1: Region \"p1\" has an area of 0";
    QTest::newRow("robot speed 0") << broken([](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, 0); })
                                   << "musb.robot.speed";
    QTest::newRow("robot speed -1") << broken([](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, -1); })
                                    << "musb.robot.speed";
    QTest::newRow("robot speed 1e-300")
        << broken([](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, 1e-300); }) << "between 0.01 and 10 m/s";
    QTest::newRow("resident speed 0") << broken([](QJsonObject &h) { setResidentMember(h, "speed", 0); })
                                      << "r01: Resident \"r01\" has the speed 0";
    QTest::newRow("dt 0.001 (86.4 million steps a day)")
        << broken([](QJsonObject &h) { setMember(h, {"musb", "parameters", "dt"}, 1e-3); }) << "musb.parameters.dt";
    QTest::newRow("search time 1e300")
        << broken([](QJsonObject &h) { setMember(h, {"musb", "parameters", "search_seconds_per_m2"}, 1e300); })
        << "search_seconds_per_m2";
    QTest::newRow("NaN in JSON") << bytes(smallHome()).replace("\"speed\":0.6", "\"speed\":NaN") << "not valid JSON";
    QTest::newRow("1e999 in JSON") << bytes(smallHome()).replace("\"speed\":0.6", "\"speed\":1e999") << "not valid JSON";
}

void TestCommandLimits::brokenHomes()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    const QString path = write(QStringLiteral("broken.json"), json);
    const Run validate = runMusb({QStringLiteral("validate"), path}, 120000);
    QCOMPARE(validate.exitCode, 1);
    QVERIFY2(QString::fromUtf8(validate.out + validate.err).contains(message), validate.out + validate.err);
    const Run plan = runMusb({QStringLiteral("plan"), path, QStringLiteral("--find"), QStringLiteral("r01"),
                              QStringLiteral("--at"), QStringLiteral("08:00"), QStringLiteral("--deadline"),
                              QStringLiteral("09:00")}, 120000);
    QCOMPARE(plan.exitCode, 1);
    QVERIFY2(QString::fromUtf8(plan.err).contains(message), plan.err);
}

void TestCommandLimits::times_data()
{
    QTest::addColumn<QString>("at");
    QTest::addColumn<QString>("deadline");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QTest::newRow("deadline before the start") << "14:00" << "13:00" << 1 << "is not after the start";
    QTest::newRow("deadline at the start") << "14:00" << "14:00" << 1 << "is not after the start";
    QTest::newRow("negative minutes") << "14:00" << "+-30" << 1 << "is not after the start";
    QTest::newRow("horizon over 24 h") << "00:00" << "+1441" << 1 << "after 24:00";
    QTest::newRow("past midnight") << "23:30" << "+45" << 1 << "after 24:00";
    QTest::newRow("+1e308 minutes") << "13:30" << "+1e308" << 1 << "after 24:00";
    QTest::newRow("+inf minutes") << "13:30" << "+inf" << 2 << "is not +MINUTES";
    QTest::newRow("+nan minutes") << "13:30" << "+nan" << 2 << "is not +MINUTES";
    QTest::newRow("25:00") << "25:00" << "26:00" << 2 << "is not a time";
    // A deadline written as a time past midnight is the same fault as +MINUTES past it.
    QTest::newRow("24:01") << "13:00" << "24:01" << 1 << "after 24:00";
    QTest::newRow("empty start") << "" << "14:00" << 2 << "--at";
}

void TestCommandLimits::times()
{
    QFETCH(QString, at);
    QFETCH(QString, deadline);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    const Run run = runMusb({QStringLiteral("plan"), defaultHome(), QStringLiteral("--find"), QStringLiteral("r01"),
                             QStringLiteral("--at"), at, QStringLiteral("--deadline"), deadline}, 120000);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY2(QString::fromUtf8(run.err).contains(message), run.err);
}

void TestCommandLimits::fullDayHorizon()
{
    // 00:00 to 24:00 at dt = 10 s: H = 8,640 steps (SPEC §5), one action per step.
    const Run run = runMusb({QStringLiteral("plan"), defaultHome(), QStringLiteral("--find"), QStringLiteral("r01,r05,r09"),
                             QStringLiteral("--at"), QStringLiteral("00:00"), QStringLiteral("--deadline"),
                             QStringLiteral("24:00"), QStringLiteral("--json")}, 300000);
    QCOMPARE(run.exitCode, 0);
    const QJsonObject plan = run.json();
    QCOMPARE(plan["steps"].toInt(), 8640);
    QCOMPARE(plan["actions"].toArray().size(), 8640);
    QVERIFY(std::isfinite(plan["value"].toDouble()));
    QCOMPARE(plan["actions"].toArray().last().toObject()["time"].toString(), QStringLiteral("23:59:50"));
}

QTEST_GUILESS_MAIN(TestCommandLimits)
#include "tst_commandlimits.moc"
