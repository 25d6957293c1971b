// `musb validate`: the default home is clean; broken files exit 1 naming the faulty feature.

#include "../musbprocess.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>

using namespace musbtest;

class TestValidateCommand : public QObject
{
    Q_OBJECT

private slots:
    void defaultHomeIsValid();
    void brokenHome_data();
    void brokenHome();
    void notJson();

private:
    QTemporaryDir m_dir;
};

namespace {

QJsonObject feature(const QJsonObject &home, const char *kind, int nth = 0)
{
    int seen = 0;
    for (const QJsonValue &f : home[QStringLiteral("features")].toArray())
        if (f[QStringLiteral("properties")][QStringLiteral("kind")].toString() == QLatin1String(kind) && seen++ == nth)
            return f.toObject();
    return {};
}

QJsonObject replaceFeature(QJsonObject home, const QJsonObject &changed)
{
    QJsonArray features = home[QStringLiteral("features")].toArray();
    for (qsizetype i = 0; i < features.size(); ++i)
        if (features[i][QStringLiteral("id")] == changed[QStringLiteral("id")])
            features[i] = changed;
    home[QStringLiteral("features")] = features;
    return home;
}

/// The doorway shortened to 0.1 m along itself (still on the shared wall): below SPEC §3's 0.3 m.
QJsonObject shortDoorway(const QJsonObject &home, QString *id)
{
    QJsonObject door = feature(home, "doorway");
    *id = door[QStringLiteral("id")].toString();
    QJsonArray coords = door[QStringLiteral("geometry")][QStringLiteral("coordinates")].toArray();
    const double ax = coords[0][0].toDouble(), ay = coords[0][1].toDouble();
    const double bx = coords[1][0].toDouble(), by = coords[1][1].toDouble();
    const double len = std::hypot(bx - ax, by - ay);
    coords[1] = QJsonArray{ax + (bx - ax) / len * 0.1, ay + (by - ay) / len * 0.1};
    QJsonObject geometry = door[QStringLiteral("geometry")].toObject();
    geometry[QStringLiteral("coordinates")] = coords;
    door[QStringLiteral("geometry")] = geometry;
    return replaceFeature(home, door);
}

QJsonObject unknownClass(const QJsonObject &home, QString *id)
{
    QJsonObject region = feature(home, "region", 1);
    *id = region[QStringLiteral("id")].toString();
    QJsonObject properties = region[QStringLiteral("properties")].toObject();
    properties[QStringLiteral("class")] = QStringLiteral("no-such-class");
    region[QStringLiteral("properties")] = properties;
    return replaceFeature(home, region);
}

QJsonObject unknownStart(QJsonObject home, QString *id)
{
    QJsonObject musb = home[QStringLiteral("musb")].toObject();
    QJsonObject robot = musb[QStringLiteral("robot")].toObject();
    robot[QStringLiteral("start_region")] = QStringLiteral("no-such-room");
    musb[QStringLiteral("robot")] = robot;
    home[QStringLiteral("musb")] = musb;
    *id = QStringLiteral("no-such-room");
    return home;
}

} // namespace

void TestValidateCommand::defaultHomeIsValid()
{
    const Run run = runMusb({QStringLiteral("validate"), defaultHome(), QStringLiteral("--json")});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.isJson());
    const QJsonObject json = run.json();
    QVERIFY(json[QStringLiteral("errors")].isArray());
    QVERIFY(json[QStringLiteral("warnings")].isArray());
    QCOMPARE(json[QStringLiteral("errors")].toArray().size(), 0);
    const Run human = runMusb({QStringLiteral("validate"), defaultHome()});
    QCOMPARE(human.exitCode, 0);
    QVERIFY(human.out.contains("0 error"));
}

void TestValidateCommand::brokenHome_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("featureId");
    const QJsonObject home = defaultHomeJson();
    QString id;
    QJsonObject broken = shortDoorway(home, &id);
    QTest::newRow("doorway too short") << writeHome(m_dir, QStringLiteral("short.json"), broken) << id;
    broken = unknownClass(home, &id);
    QTest::newRow("unknown class") << writeHome(m_dir, QStringLiteral("class.json"), broken) << id;
    broken = unknownStart(home, &id);
    QTest::newRow("unknown start region") << writeHome(m_dir, QStringLiteral("start.json"), broken) << id;
}

void TestValidateCommand::brokenHome()
{
    QFETCH(QString, path);
    QFETCH(QString, featureId);
    QVERIFY(!featureId.isEmpty());
    const Run run = runMusb({QStringLiteral("validate"), path});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains(featureId.toUtf8()), run.err.constData());
    QVERIFY(run.err.contains("error: "));

    const Run json = runMusb({QStringLiteral("validate"), path, QStringLiteral("--json")});
    QCOMPARE(json.exitCode, 1);
    QVERIFY(json.isJson());
    const QJsonArray errors = json.json()[QStringLiteral("errors")].toArray();
    QVERIFY(!errors.isEmpty());
    bool named = false;
    for (const QJsonValue &e : errors) {
        QVERIFY(e[QStringLiteral("feature")].isString());
        QVERIFY(!e[QStringLiteral("message")].toString().isEmpty());
        named = named || e[QStringLiteral("feature")].toString().contains(featureId)
                || e[QStringLiteral("message")].toString().contains(featureId);
    }
    QVERIFY(named);

    // Planning over a broken home is refused the same way, one line per fault, naming the file.
    const QString r = defaultHomeJson()[QStringLiteral("residents")].toArray().at(0)[QStringLiteral("id")].toString();
    const Run plan = runMusb({"plan", path, "--find", r, "--at", "13:30", "--deadline", "14:00"});
    QCOMPARE(plan.exitCode, 1);
    QVERIFY(plan.err.contains(featureId.toUtf8()));
    QVERIFY(plan.err.contains(path.toUtf8()));
    QVERIFY(plan.out.isEmpty());
}

void TestValidateCommand::notJson()
{
    const QString path = writeFile(m_dir, QStringLiteral("bad.json"), "{ \"type\": \"FeatureCollection\", ");
    const Run run = runMusb({QStringLiteral("validate"), path});
    QCOMPARE(run.exitCode, 1);
    QVERIFY(!run.err.isEmpty());
    const Run json = runMusb({QStringLiteral("validate"), path, QStringLiteral("--json")});
    QCOMPARE(json.exitCode, 1);
    QVERIFY(json.isJson());
    QVERIFY(!json.json()[QStringLiteral("errors")].toArray().isEmpty());
}

QTEST_GUILESS_MAIN(TestValidateCommand)
#include "tst_validatecommand.moc"
