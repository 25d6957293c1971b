// The limits of one home (issue #8) and numbers that are not numbers, through the loader and the
// validator: each gives one clear error naming the feature, never a hang, a crash or an exception.

#include "limitstesthomes.h"

#include "document/homefile.h"
#include "model/validation.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace musbtest;

namespace {

struct Case
{
    const char *name;
    Breakage apply;
    const char *feature; ///< the feature the error names
    const char *message; ///< a substring of its message
};

QJsonArray manyCorners(int corners)
{
    // The hall's bottom edge split into corners - 3 collinear pieces: a valid square.
    QJsonArray points;
    const int bottom = corners - 3;
    for (int i = 0; i <= bottom; ++i)
        points.append(QJsonArray{4.0 * i / bottom, 0});
    points.append(QJsonArray{4, 4});
    points.append(QJsonArray{0, 4});
    points.append(QJsonArray{0, 0});
    return polygonOf(points);
}

/// count private rooms of 1 m² in a row above the hall, with no residents; fills the region count.
void addRooms(QJsonObject &home, int count)
{
    QJsonArray features = home["features"].toArray();
    for (int i = 0; i < count; ++i)
        features.append(regionFeature(QStringLiteral("x%1").arg(i), "private",
                                      ring({{double(i), 10}, {i + 1.0, 10}, {i + 1.0, 11}, {double(i), 11}})));
    home["features"] = features;
}

void addResidents(QJsonObject &home, int count)
{
    QJsonArray residents = home["residents"].toArray();
    for (int i = 0; i < count; ++i)
        residents.append(QJsonObject{{"id", QStringLiteral("extra%1").arg(i)}, {"name", "Extra"}, {"room", "p1"},
                                     {"schedule", QJsonArray{}}});
    home["residents"] = residents;
}

const std::vector<Case> &cases()
{
    static const std::vector<Case> all = {
        // sizes
        {"10,001 corners", [](QJsonObject &h) { setRegionRing(h, 0, manyCorners(10001)); },
         "hall", "at most 10000 corners"},
        {"5,001 regions", [](QJsonObject &h) { addRooms(h, 4999); }, "features", "5001 regions; at most 5000"},
        {"2,001 residents", [](QJsonObject &h) { addResidents(h, 2000); }, "residents", "2001 residents; at most 2000"},
        // coordinates
        {"1e308 coordinates", [](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {1e308, 0}, {1e308, 4}, {4, 4}})); },
         "p1", "farther than 100 km"},
        {"-1e308 coordinates", [](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {8, -1e308}, {8, 4}, {4, 4}})); },
         "p1", "farther than 100 km"},
        {"zero-area room", [](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {6, 0}, {8, 0}})); }, "p1", "degenerate"},
        {"zero-area repeated corner", [](QJsonObject &h) { setRegionRing(h, 1, ring({{4, 0}, {4, 0}, {4, 0}})); },
         "p1", "distinct corner points"},
        // speeds and steps
        {"robot speed 0", [](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, 0); }, "musb.robot.speed", "positive"},
        {"robot speed -1", [](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, -1); }, "musb.robot.speed", "positive"},
        {"robot speed 1e-300", [](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, 1e-300); },
         "musb.robot.speed", "between 0.01 and 10 m/s"},
        {"robot speed 1e300", [](QJsonObject &h) { setMember(h, {"musb", "robot", "speed"}, 1e300); },
         "musb.robot.speed", "between 0.01 and 10 m/s"},
        {"resident speed 0", [](QJsonObject &h) { setResidentMember(h, "speed", 0); }, "r01", "must be positive"},
        {"resident speed -0.5", [](QJsonObject &h) { setResidentMember(h, "speed", -0.5); }, "r01", "must be positive"},
        {"resident speed 1e-300", [](QJsonObject &h) { setResidentMember(h, "speed", 1e-300); }, "r01", "between 0.01 and 10"},
        {"dt 0.001", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "dt"}, 1e-3); },
         "musb.parameters.dt", "between 1 and 3600 s"},
        {"dt 1e300", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "dt"}, 1e300); },
         "musb.parameters.dt", "between 1 and 3600 s"},
        {"dt 0", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "dt"}, 0); }, "musb.parameters.dt", "positive"},
        {"analyzer_dt 1e-9", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "analyzer_dt"}, 1e-9); },
         "musb.parameters.analyzer_dt", "between 1 and 3600 s"},
        {"search time 1e300", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "search_seconds_per_m2"}, 1e300); },
         "musb.parameters.search_seconds_per_m2", "between 0.001 and 3600"},
        {"dwell 1e300", [](QJsonObject &h) { setMember(h, {"musb", "parameters", "dwell_minutes"}, 1e300); },
         "musb.parameters.dwell_minutes", "between 0.1 and 1440"},
        {"sensing range 1e300", [](QJsonObject &h) { setMember(h, {"musb", "robot", "sensing_range"}, 1e300); },
         "musb.robot.sensing_range", "between 0.001 and 1000 m"},
        // times
        {"item ends before it starts", [](QJsonObject &h) {
             QJsonArray s = h["residents"].toArray()[0].toObject()["schedule"].toArray();
             QJsonObject item = s[0].toObject();
             item["end"] = "07:00";
             s[0] = item;
             setResidentMember(h, "schedule", s);
         }, "r01", "07:00"},
    };
    return all;
}

bool hasFault(const musb::Issues &issues, const std::string &feature, const QString &message)
{
    for (const musb::Issue &i : issues)
        if (i.isError() && i.feature == feature && QString::fromStdString(i.message).contains(message))
            return true;
    return false;
}

} // namespace

class TestHomeLimits : public QObject
{
    Q_OBJECT

private slots:
    void smallHomeIsValid();
    void faultsAreReported_data();
    void faultsAreReported();
    void limitsAreInclusive();
    void nonFiniteNumbersInTheModel_data();
    void nonFiniteNumbersInTheModel();
    void nonFiniteJsonIsRefused();
};

void TestHomeLimits::smallHomeIsValid()
{
    const musb::doc::LoadResult r = musb::doc::parseHome(bytes(smallHome()));
    QVERIFY2(r.ok(), qPrintable(describe(r.issues)));
    const musb::Issues issues = musb::doc::checkHome(*r.document);
    QVERIFY2(!musb::hasErrors(issues), qPrintable(describe(issues)));
}

void TestHomeLimits::faultsAreReported_data()
{
    QTest::addColumn<int>("index");
    for (size_t i = 0; i < cases().size(); ++i)
        QTest::newRow(cases()[i].name) << int(i);
}

void TestHomeLimits::faultsAreReported()
{
    QFETCH(int, index);
    const Case &c = cases()[size_t(index)];
    QJsonObject home = smallHome();
    c.apply(home);
    const musb::doc::LoadResult r = musb::doc::parseHome(bytes(home));
    QVERIFY(r.document); // a fault of one member, not of the whole file
    musb::Issues all = r.issues;
    const musb::Issues checked = musb::doc::checkHome(*r.document);
    all.insert(all.end(), checked.begin(), checked.end());
    QVERIFY2(hasFault(all, c.feature, QString::fromUtf8(c.message)), qPrintable(describe(all)));
}

void TestHomeLimits::limitsAreInclusive()
{
    // 10,000 corners, 5,000 regions and 2,000 residents are still homes.
    QJsonObject home = smallHome();
    setRegionRing(home, 0, manyCorners(10000));
    addRooms(home, 4998);
    addResidents(home, 1999);
    const musb::doc::LoadResult r = musb::doc::parseHome(bytes(home));
    QVERIFY(r.document);
    QCOMPARE(r.document->home.regions.size(), size_t(5000));
    QCOMPARE(r.document->home.residents.size(), size_t(2000));
    QCOMPARE(r.document->home.regions[0].polygon.outer().size(), size_t(10001));
    musb::Issues all = r.issues;
    const musb::Issues checked = musb::doc::checkHome(*r.document);
    all.insert(all.end(), checked.begin(), checked.end());
    for (const musb::Issue &i : all)
        QVERIFY2(!QString::fromStdString(i.message).contains(QStringLiteral("at most")), i.message.c_str());
}

void TestHomeLimits::nonFiniteNumbersInTheModel_data()
{
    // JSON cannot carry NaN or infinities, but a home built in code (a database row, the editor) can.
    QTest::addColumn<QString>("what");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("feature");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto &[what, feature] : {std::pair{"x", "p1"}, std::pair{"robot speed", "musb.robot.speed"},
                                        std::pair{"resident speed", "r01"}, std::pair{"dt", "musb.parameters.dt"},
                                        std::pair{"gamma", "musb.parameters.gamma"}}) {
        QTest::newRow(qPrintable(QStringLiteral("%1 NaN").arg(what))) << QString(what) << nan << QString(feature);
        QTest::newRow(qPrintable(QStringLiteral("%1 +inf").arg(what))) << QString(what) << inf << QString(feature);
        QTest::newRow(qPrintable(QStringLiteral("%1 -inf").arg(what))) << QString(what) << -inf << QString(feature);
    }
}

void TestHomeLimits::nonFiniteNumbersInTheModel()
{
    QFETCH(QString, what);
    QFETCH(double, value);
    QFETCH(QString, feature);
    musb::doc::LoadResult r = musb::doc::parseHome(bytes(smallHome()));
    QVERIFY(r.ok());
    musb::Home &home = r.document->home;
    if (what == u"x")
        home.regions[1].polygon.outer()[1].x(value);
    else if (what == u"robot speed")
        home.params.robotSpeed = value;
    else if (what == u"resident speed")
        home.residents[0].speed = value;
    else if (what == u"dt")
        home.params.dt = value;
    else
        home.params.gamma = value;
    const musb::Issues issues = musb::validate(home);
    bool named = false;
    for (const musb::Issue &i : issues)
        named = named || (i.isError() && i.feature == feature.toStdString());
    QVERIFY2(named, qPrintable(describe(issues)));
}

void TestHomeLimits::nonFiniteJsonIsRefused()
{
    for (const char *number : {"NaN", "Infinity", "-Infinity", "1e999", "-1e999"}) {
        QByteArray text = bytes(smallHome());
        text.replace("\"speed\":0.6", QByteArray("\"speed\":") + number);
        const musb::doc::LoadResult r = musb::doc::parseHome(text);
        QVERIFY2(!r.document || musb::hasErrors(r.issues), number);
        QVERIFY2(!r.issues.empty() && !r.issues.front().message.empty(), number);
    }
}

QTEST_GUILESS_MAIN(TestHomeLimits)
#include "tst_homelimits.moc"
