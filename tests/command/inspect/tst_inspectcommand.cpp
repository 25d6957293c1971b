// `musb inspect`: every likelihood component is a distribution over the regions, the weights sum
// to 1, a detection pins L_lkr to its region, and the priorities hold Eq. 15.

#include "../musbprocess.h"

#include "document/homefile.h"
#include "model/date.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>

using namespace musbtest;

class TestInspectCommand : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void components_data();
    void components();
    void weights();
    void lastKnownAfterDetection();
    void priority_data();
    void priority();
    void humanForm();

private:
    QStringList base(const QString &component) const;

    musb::Home m_home;
    QString m_resident;
    QString m_date = QStringLiteral("2024-05-06");
};

void TestInspectCommand::initTestCase()
{
    musb::doc::LoadResult loaded = musb::doc::loadHomeFile(defaultHome());
    QVERIFY(loaded.ok());
    m_home = loaded.document->home;
    QVERIFY(m_home.residents.size() >= 4);
    m_resident = QString::fromStdString(m_home.residents[3].id);
}

QStringList TestInspectCommand::base(const QString &component) const
{
    return {QStringLiteral("inspect"), defaultHome(), QStringLiteral("--component"), component,
            QStringLiteral("--date"), m_date, QStringLiteral("--json")};
}

void TestInspectCommand::components_data()
{
    QTest::addColumn<QString>("component");
    QTest::addColumn<QString>("at");
    for (const char *c : {"schedule", "last-known", "learned", "environment", "combined"})
        for (const char *t : {"08:30", "14:05", "23:59"})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2").arg(QLatin1String(c), QLatin1String(t))))
                << QString::fromLatin1(c) << QString::fromLatin1(t);
}

void TestInspectCommand::components()
{
    QFETCH(QString, component);
    QFETCH(QString, at);
    const Run run = runMusb(base(component) + QStringList{"--resident", m_resident, "--at", at});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.isJson());
    const QJsonObject json = run.json();
    QCOMPARE(json[QStringLiteral("resident")].toString(), m_resident);
    QCOMPARE(json[QStringLiteral("component")].toString(), component);
    QCOMPARE(json[QStringLiteral("time")].toString(), at + QStringLiteral(":00"));
    const QJsonObject values = json[QStringLiteral("values")].toObject();
    QCOMPARE(values.size(), qsizetype(m_home.regions.size()));
    double sum = 0;
    for (const musb::Region &r : m_home.regions) {
        const QJsonValue v = values[QString::fromStdString(r.id)];
        QVERIFY2(v.isDouble(), r.id.c_str());
        QVERIFY(v.toDouble() >= 0 && v.toDouble() <= 1);
        sum += v.toDouble();
    }
    QVERIFY2(std::abs(sum - 1) <= 1e-9, qPrintable(QString::number(sum, 'g', 17)));
}

void TestInspectCommand::weights()
{
    const Run run = runMusb(base(QStringLiteral("weights")) + QStringList{"--resident", m_resident, "--at", "14:05"});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject values = run.json()[QStringLiteral("values")].toObject();
    double sum = 0;
    for (const char *k : {"s", "lkr", "l", "env"}) {
        QVERIFY2(values[QLatin1String(k)].isDouble(), k);
        sum += values[QLatin1String(k)].toDouble();
    }
    QVERIFY(std::abs(sum - 1) <= 1e-9);
}

// Eq. 4 at t = t_d: the reach set within 0 m is the region itself, so L_lkr is 1 there.
void TestInspectCommand::lastKnownAfterDetection()
{
    const QString region = QString::fromStdString(m_home.regions[1].id);
    const QString seen = m_resident + u'@' + region + QStringLiteral("@14:00");
    const Run run = runMusb(base(QStringLiteral("last-known"))
                         + QStringList{"--resident", m_resident, "--at", "14:00", "--seen", seen});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject values = run.json()[QStringLiteral("values")].toObject();
    QVERIFY(std::abs(values[region].toDouble() - 1) <= 1e-9);
    // Without the detection it is uniform.
    const Run none = runMusb(base(QStringLiteral("last-known")) + QStringList{"--resident", m_resident, "--at", "14:00"});
    const double uniform = 1.0 / double(m_home.regions.size());
    QVERIFY(std::abs(none.json()[QStringLiteral("values")][region].toDouble() - uniform) <= 1e-9);
}

void TestInspectCommand::priority_data()
{
    QTest::addColumn<QString>("time");
    QTest::addColumn<bool>("inside");
    QTest::newRow("start") << "13:30" << true;
    QTest::newRow("middle") << "14:00" << true;
    QTest::newRow("last step") << "14:29:55" << true;
    QTest::newRow("before") << "13:00" << false;
    QTest::newRow("after") << "15:00" << false;
}

void TestInspectCommand::priority()
{
    QFETCH(QString, time);
    QFETCH(bool, inside);
    QStringList find;
    for (int i = 0; i < 4; ++i)
        find << QString::fromStdString(m_home.residents[size_t(i)].id);
    const Run run = runMusb(base(QStringLiteral("priority"))
                         + QStringList{"--find", find.join(u','), "--at", "13:30", "--deadline", "14:30", "--time", time});
    QCOMPARE(run.exitCode, 0);
    const QJsonObject json = run.json();
    QVERIFY(!json.contains(QStringLiteral("resident")));
    const QJsonObject values = json[QStringLiteral("values")].toObject();
    QCOMPARE(values.size(), find.size());
    // β_p(T) from the schedule of that date (SPEC §4), computed here independently.
    const musb::Date date = *musb::Date::parse(m_date.toStdString());
    const double t = *musb::parseTimeOfDay(time.toStdString());
    double weighted = 0;
    bool someoneAvailable = false;
    for (const QString &id : find) {
        const musb::Resident *r = m_home.findResident(id.toStdString());
        bool available = true;
        for (const musb::ScheduleItem &item : r->itemsOn(date))
            if (!item.available && t >= item.start && t < item.end)
                available = false;
        const double pi = values[id].toDouble(-1);
        QVERIFY(pi >= 0 && pi <= 1 + 1e-12);
        weighted += available ? pi : 0;
        someoneAvailable = someoneAvailable || available;
        if (!inside)
            QCOMPARE(pi, 0.0);
    }
    if (inside && someoneAvailable)
        QVERIFY2(std::abs(weighted - 1) <= 1e-9, qPrintable(QString::number(weighted, 'g', 17))); // Eq. 15
}

void TestInspectCommand::humanForm()
{
    const Run run = runMusb({"inspect", defaultHome(), "--resident", m_resident, "--at", "14:05", "--component", "combined"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.contains("sum"));
    QVERIFY(run.out.count('\n') <= 20); // top 15, the rest summed
}

QTEST_GUILESS_MAIN(TestInspectCommand)
#include "tst_inspectcommand.moc"
