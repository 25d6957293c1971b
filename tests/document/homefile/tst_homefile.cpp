// Home files (SPEC §9): round trips, unknown members, parse faults, atomic saves, the default home.

#include "../../issuestext.h"

#include "document/homefile.h"
#include "simulation/floorgenerator.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <boost/geometry.hpp>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

using namespace musb;
using namespace musb::doc;
using musb::test::describe;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/homefile");
const QString kDefaultHome = QStringLiteral(MUSB_FLOORPLANS "/default-home.json");

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

/// True if some error names `feature` and its message contains `text`.
bool hasFault(const Issues &issues, const QString &feature, const QString &text)
{
    return std::any_of(issues.begin(), issues.end(), [&](const Issue &i) {
        return i.isError() && QString::fromStdString(i.feature) == feature
               && QString::fromStdString(i.message).contains(text, Qt::CaseInsensitive);
    });
}

/// A small valid home file; the fault cases below each break one member of it.
const char *kBase = R"({
  "type": "FeatureCollection",
  "musb": {
    "format": "musb-home", "version": 1, "name": "Base",
    "room_classes": [
      {"id": "common", "name": "Common room", "spare_time_weight": 0.4},
      {"id": "private", "name": "Private room", "spare_time_weight": 0.2, "private": true}
    ],
    "own_room_weight": 0.4,
    "robot": {"speed": 0.6, "sensing_range": 1.8, "start_region": "hall"},
    "parameters": {"dt": 10, "cooldown": 4}
  },
  "features": [
    {"type": "Feature", "id": "hall", "properties": {"kind": "region", "name": "Hall", "class": "common"},
     "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [6, 0], [6, 6], [0, 6], [0, 0]]]}},
    {"type": "Feature", "id": "room", "properties": {"kind": "region", "name": "Room", "class": "private"},
     "geometry": {"type": "Polygon", "coordinates": [[[6, 0], [10, 0], [10, 6], [6, 6], [6, 0]]]}},
    {"type": "Feature", "id": "door", "properties": {"kind": "doorway", "between": ["hall", "room"]},
     "geometry": {"type": "LineString", "coordinates": [[6, 2], [6, 3]]}}
  ],
  "residents": [
    {"id": "r01", "name": "Alice", "room": "room", "speed": 0.15,
     "schedule": [{"start": "08:00", "end": "09:00", "region": "hall", "available": true, "title": "Breakfast",
                   "days": ["mon"]}],
     "absent": [{"from": "2024-01-01", "to": "2024-01-05"}]}
  ]
})";

QByteArray base() { return QByteArray(kBase); }

const char *kDoor = R"("geometry": {"type": "LineString", "coordinates": [[6, 2], [6, 3]]}})";

/// The base file with one more feature after the doorway (a lift or stairs).
QByteArray withFeature(const char *feature)
{
    QByteArray json = base();
    return json.replace(kDoor, QByteArray(kDoor) + ",\n    " + feature);
}

const char *kLift = R"({"type": "Feature", "id": "lift-a", "properties": {"kind": "lift", "stops": [)"
                    R"({"level": "L0", "region": "hall"}, {"level": "L0", "region": "room"}]},)"
                    R"( "geometry": {"type": "MultiPoint", "coordinates": [[1, 1], [7, 1]]}})";

QByteArray withLift(const char *from, const char *to)
{
    QByteArray lift(kLift);
    if (!lift.contains(from))
        qFatal("test bug: \"%s\" is not in the lift", from);
    return withFeature(lift.replace(from, to).constData());
}

QByteArray replaced(const char *from, const char *to)
{
    QByteArray json = base();
    const qsizetype at = json.indexOf(from);
    if (at < 0)
        qFatal("test bug: \"%s\" is not in the base file", from);
    return json.replace(at, qsizetype(qstrlen(from)), to);
}

} // namespace

class TestHomeFile final : public QObject
{
    Q_OBJECT

private slots:
    void baseIsValid();
    void roundTrip_data();
    void roundTrip();
    void unknownMembersSurviveAtEveryLevel();
    void polygonsAreNormalised();
    void numbersAndTimesAreFormatted();
    void parseFault_data();
    void parseFault();
    void severalFaultsAreAllReported();
    void fileFault_data();
    void fileFault();
    void truncatedFileGivesLineAndColumn();
    void oversizedFileIsRefused();
    void failedSaveLeavesOldFile_data();
    void failedSaveLeavesOldFile();
    void failedWriteLeavesOldFile();
    void defaultHomeLoadsClean();
    void floorplansSaveBackByteForByte();
    void multiLevelFileSavesBackByteForByte();
    void levelFault_data();
    void levelFault();
    void defaultHomeMirrorsTable1();
    void defaultHomeIsTheGeneratorsOutput();
};

void TestHomeFile::baseIsValid()
{
    const LoadResult r = parseHome(base());
    QVERIFY2(r.ok(), qPrintable(describe(r.issues)));
    QVERIFY2(!hasErrors(checkHome(*r.document)), qPrintable(describe(checkHome(*r.document))));
}

void TestHomeFile::roundTrip_data()
{
    QTest::addColumn<QString>("path");
    QTest::newRow("every member") << kData + QStringLiteral("/full.json");
    QTest::newRow("default home") << kDefaultHome;
    QTest::newRow("three levels") << kData + QStringLiteral("/levels.json");
}

void TestHomeFile::floorplansSaveBackByteForByte()
{
    const QDir dir(QStringLiteral(MUSB_FLOORPLANS));
    const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files);
    QVERIFY(!files.isEmpty());
    for (const QString &name : files) {
        const QByteArray bytes = readAll(dir.filePath(name));
        const LoadResult r = parseHome(bytes);
        QVERIFY2(r.ok(), qPrintable(name + u'\n' + describe(r.issues)));
        QVERIFY2(serializeHome(*r.document) == bytes, qPrintable(name + QStringLiteral(" does not save back byte for byte")));
    }
}

void TestHomeFile::multiLevelFileSavesBackByteForByte()
{
    const QByteArray bytes = readAll(kData + QStringLiteral("/levels.json"));
    const LoadResult r = parseHome(bytes);
    QVERIFY2(r.ok(), qPrintable(describe(r.issues)));
    QCOMPARE(serializeHome(*r.document), bytes);
    const Issues issues = checkHome(*r.document);
    QVERIFY2(issues.empty(), qPrintable(describe(issues)));

    const HomeDocument &d = *r.document;
    const Home &h = d.home;
    QCOMPARE(h.levels.size(), size_t(3));
    QCOMPARE(h.levels[1].elevation, 3.2);
    QCOMPARE(h.levels[1].map, std::string("first.yaml"));
    QVERIFY(h.levels[2].map.empty());
    QCOMPARE(h.regions[2].level, std::string("L1"));
    QCOMPARE(h.doorways[2].level, std::string("L2"));
    QCOMPARE(h.connectors.size(), size_t(2));
    const Connector &lift = h.connectors[0];
    QVERIFY(lift.isLift());
    QCOMPARE(lift.name, std::string("Lift A"));
    QCOMPARE(lift.stops.size(), size_t(3));
    QCOMPARE(lift.stops[2].level, std::string("L2"));
    QCOMPARE(lift.stops[2].region, std::string("hall2"));
    QCOMPARE(lift.stops[1].door.y(), 0.2);
    QCOMPARE(lift.outOfService.size(), size_t(1));
    QCOMPARE(lift.outOfService[0].end, 3.5 * 3600);
    const Connector &stairs = h.connectors[1];
    QVERIFY(!stairs.isLift());
    QCOMPARE(stairs.seconds, 45.0);
    QCOMPARE(stairs.stops[1].door.x(), 5.0);
    QVERIFY(h.residents[0].stairs);
    QVERIFY(!h.residents[1].stairs);
    // Unknown members of levels, connectors, stops and windows are kept where they were.
    QCOMPARE(d.extraLevel.value(QStringLiteral("L0"))[u"x_note"].toString(), QStringLiteral("entrance"));
    QCOMPARE(d.extraFeatureProperties.value(QStringLiteral("lift-a"))[u"x_vendor"].toString(), QStringLiteral("Kone"));
    QCOMPARE(d.extraGeometry.value(QStringLiteral("lift-a"))[u"x_note"].toString(), QStringLiteral("cabin doors"));
    QCOMPARE(d.extraStop.value(QStringLiteral("lift-a#0"))[u"x_button"].toString(), QStringLiteral("G"));
    QCOMPARE(d.extraOutOfService.value(QStringLiteral("lift-a#0"))[u"why"].toString(), QStringLiteral("maintenance"));
    QVERIFY(d.extraMusb.isEmpty());

    // A home without levels writes none of the new members.
    const QByteArray single = serializeHome(*parseHome(base()).document);
    for (const char *member : {"\"levels\"", "\"level\"", "\"stairs\"", "\"stops\""})
        QVERIFY2(!single.contains(member), member);
}

void TestHomeFile::levelFault_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("feature");
    QTest::addColumn<QString>("message");

    QTest::newRow("a lift as a polygon")
        << withLift(R"("type": "MultiPoint", "coordinates": [[1, 1], [7, 1]])",
                    R"("type": "Polygon", "coordinates": [[[1, 1], [2, 1], [2, 2], [1, 1]]])")
        << "lift-a" << "the geometry must be a MultiPoint of the stops' doors, not \"Polygon\"";
    QTest::newRow("fewer doors than stops") << withLift("[[1, 1], [7, 1]]", "[[1, 1]]") << "lift-a"
                                            << "the geometry has 1 positions for 2 stops";
    QTest::newRow("a door that is not a position") << withLift("[7, 1]", "[7]") << "lift-a"
                                                   << "position 2 of the MultiPoint must be [x, y]";
    QTest::newRow("a stop that is not an object") << withLift(R"({"level": "L0", "region": "room"})", "\"room\"")
                                                  << "lift-a" << "stop 2: must be an object";
    QTest::newRow("no stops") << withLift(R"("stops": [)", R"("halts": [)") << "lift-a" << "\"stops\" is missing";
    QTest::newRow("a level that is not text") << withLift(R"("level": "L0", "region": "hall")", R"("level": 0, "region": "hall")")
                                              << "lift-a" << "stop 1: \"level\" must be a string";
    QTest::newRow("a wait that is not a number")
        << withLift(R"("kind": "lift",)", R"("kind": "lift", "mean_wait_seconds": "long",)") << "lift-a"
        << "\"mean_wait_seconds\" must be a number";
    QTest::newRow("an out_of_service time")
        << withLift(R"("kind": "lift",)", R"("kind": "lift", "out_of_service": [{"start": "25:00", "end": "26:00"}],)")
        << "lift-a" << "out_of_service window 1: \"start\" is \"25:00\"";
    QTest::newRow("stairs as a polygon")
        << withFeature(R"({"type": "Feature", "id": "st", "properties": {"kind": "stairs", "stops": [], "seconds": 40},)"
                       R"( "geometry": {"type": "Point", "coordinates": [1, 1]}})")
        << "st" << "a LineString or MultiPoint of the two ends";
    QTest::newRow("levels not a list")
        << replaced(R"("parameters": {"dt": 10, "cooldown": 4})", R"("parameters": {"dt": 10, "cooldown": 4}, "levels": {})")
        << "musb.levels" << "musb.levels must be an array of levels, not an object";
    QTest::newRow("a level without id")
        << replaced(R"("parameters": {"dt": 10, "cooldown": 4})",
                    R"("parameters": {"dt": 10, "cooldown": 4}, "levels": [{"name": "Ground"}])")
        << "musb.levels[0]" << "musb.levels[0] has no \"id\"";
    QTest::newRow("an elevation that is not a number")
        << replaced(R"("parameters": {"dt": 10, "cooldown": 4})",
                    R"("parameters": {"dt": 10, "cooldown": 4}, "levels": [{"id": "L0", "elevation": "low"}])")
        << "L0" << "level \"L0\": \"elevation\" must be a number";
    QTest::newRow("a region's level that is not text")
        << replaced(R"("kind": "region", "name": "Hall")", R"("kind": "region", "level": 1, "name": "Hall")") << "hall"
        << "region \"hall\": \"level\" must be a string";
    QTest::newRow("stairs that are not true or false")
        << replaced(R"("speed": 0.15,)", R"("speed": 0.15, "stairs": "no",)") << "r01"
        << "resident \"r01\": \"stairs\" must be true or false";
}

void TestHomeFile::levelFault()
{
    parseFault();
}

void TestHomeFile::roundTrip()
{
    QFETCH(QString, path);
    const LoadResult first = loadHomeFile(path);
    QVERIFY2(first.ok(), qPrintable(describe(first.issues)));

    QTemporaryDir dir;
    const QString saved = dir.filePath(QStringLiteral("saved.json"));
    QString error;
    QVERIFY2(saveHomeFile(*first.document, saved, &error), qPrintable(error));
    const LoadResult second = loadHomeFile(saved);
    QVERIFY2(second.ok(), qPrintable(describe(second.issues)));
    const auto diff = documentDifference(*first.document, *second.document);
    QVERIFY2(!diff, qPrintable(diff.value_or(QString())));

    // Same document, same bytes: twice from one document, and once more after reading back.
    QCOMPARE(serializeHome(*first.document), serializeHome(*first.document));
    QCOMPARE(serializeHome(*second.document), readAll(saved));
}

void TestHomeFile::unknownMembersSurviveAtEveryLevel()
{
    const LoadResult loaded = loadHomeFile(kData + QStringLiteral("/full.json"));
    QVERIFY2(loaded.ok(), qPrintable(describe(loaded.issues)));
    const QJsonObject top = QJsonDocument::fromJson(serializeHome(*loaded.document)).object();
    const QJsonObject musb = top[u"musb"].toObject();
    QCOMPARE(top[u"bbox"].toArray(), (QJsonArray{0, 0, 12, 6}));
    QCOMPARE(top[u"x_top"].toObject()[u"note"].toString(), QStringLiteral("kept at the top"));
    QCOMPARE(musb[u"site"].toString(), QStringLiteral("Maple Grove"));
    QCOMPARE(musb[u"map"].toString(), QStringLiteral("maps/floor.yaml"));
    QCOMPARE(musb[u"robot"].toObject()[u"model"].toString(), QStringLiteral("TIAGo"));
    QCOMPARE(musb[u"parameters"].toObject()[u"x_experimental"].toArray(), (QJsonArray{1, 2, 3}));
    QCOMPARE(musb[u"room_classes"].toArray()[0].toObject()[u"icon"].toString(), QStringLiteral("sofa"));

    const QJsonArray features = top[u"features"].toArray();
    const QJsonObject hall = features[0].toObject();
    QCOMPARE(hall[u"id"].toString(), QStringLiteral("hall"));
    QCOMPARE(hall[u"bbox"].toArray(), (QJsonArray{0, 0, 6, 6}));
    QCOMPARE(hall[u"properties"].toObject()[u"floor_material"].toString(), QStringLiteral("oak"));
    QCOMPARE(hall[u"properties"].toObject()[u"robot_quiet"].toArray()[0].toObject()[u"why"].toString(),
             QStringLiteral("night"));
    QCOMPARE(hall[u"geometry"].toObject()[u"note"].toString(), QStringLiteral("clockwise on purpose"));
    QCOMPARE(features[3].toObject()[u"properties"].toObject()[u"width_label"].toString(), QStringLiteral("90 cm"));

    const QJsonObject alice = top[u"residents"].toArray()[0].toObject();
    QCOMPARE(alice[u"pronouns"].toString(), QStringLiteral("she"));
    QCOMPARE(alice[u"schedule"].toArray()[0].toObject()[u"menu"].toString(), QStringLiteral("vegan"));
    QCOMPARE(alice[u"absent"].toArray()[0].toObject()[u"ward"].toString(), QStringLiteral("B2"));

    // Known members went into the model, not into the extras.
    const Home &home = loaded.document->home;
    QCOMPARE(home.params.dt, 5.0);
    QCOMPARE(home.params.cooldown, 3);
    QCOMPARE(home.params.hDrives, false);
    QCOMPARE(home.params.searchDetectProb, 0.8);
    QCOMPARE(home.params.dwellMinutes, 20.0);
    QCOMPARE(home.params.learnedMinDays, 5);
    QCOMPARE(home.params.robotSpeed, 0.5);
    QCOMPARE(home.params.sensingRange, 2.25);
    QVERIFY(home.regions[1].robotAllowed == false);
    QVERIFY(home.doorways[1].closed);
    QCOMPARE(home.regions[0].robotQuiet.size(), size_t(2));
    QCOMPARE(home.regions[0].robotQuiet[1].end, 6 * 3600.0 + 30 * 60 + 30);
    QCOMPARE(home.residents[0].schedule[1].start, 10 * 3600.0 + 30);
    QCOMPARE(home.residents[0].schedule[1].days.size(), size_t(2));
    QVERIFY(home.residents[0].schedule[1].days[1] == Weekday::Thu);
    QVERIFY(home.residents[0].schedule[2].available); // default
    QCOMPARE(home.residents[0].schedule[2].date->toString(), std::string("2024-02-29"));
    QCOMPARE(home.residents[1].speed, 0.15); // default
    QCOMPARE(home.residents[0].absent[0].reason, std::string("hospital"));
    QVERIFY(!loaded.document->extraParameters.contains(QStringLiteral("dt")));
}

void TestHomeFile::polygonsAreNormalised()
{
    const LoadResult loaded = loadHomeFile(kData + QStringLiteral("/full.json"));
    QVERIFY(loaded.ok());
    const Polygon &hall = loaded.document->home.regions[0].polygon; // clockwise in the file
    QCOMPARE(boost::geometry::area(hall), 36.0);
    QCOMPARE(hall.outer().size(), size_t(5));
    QCOMPARE(hall.outer().front().x(), hall.outer().back().x());
    QCOMPARE(hall.outer().front().y(), hall.outer().back().y());
    // Counter-clockwise: the shoelace sum is positive.
    double twiceArea = 0;
    for (size_t i = 0; i + 1 < hall.outer().size(); ++i)
        twiceArea += hall.outer()[i].x() * hall.outer()[i + 1].y() - hall.outer()[i + 1].x() * hall.outer()[i].y();
    QCOMPARE(twiceArea, 72.0);
}

void TestHomeFile::numbersAndTimesAreFormatted()
{
    LoadResult loaded = parseHome(base());
    QVERIFY(loaded.ok());
    HomeDocument &doc = *loaded.document;
    doc.home.doorways[0].a = Point(6.000000000001, 2.1234564999);
    doc.home.doorways[0].b = Point(6.5, -0.0000001);
    doc.home.residents[0].schedule[0].start = 8 * 3600 + 30; // 08:00:30
    doc.home.residents[0].schedule[0].end = 9 * 3600;        // 09:00
    const QByteArray text = serializeHome(doc);
    QVERIFY2(text.contains("\"coordinates\": [[6, 2.123456], [6.5, 0]]"), text.constData());
    QVERIFY(text.contains("{\"start\": \"08:00:30\", \"end\": \"09:00\", \"region\": \"hall\""));
    QVERIFY(text.contains("\"spare_time_weight\": 0.2"));
    QVERIFY(text.startsWith("{\n  \"type\": \"FeatureCollection\",\n  \"musb\": {"));
    QVERIFY(text.endsWith("}\n"));
}

void TestHomeFile::parseFault_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("feature");
    QTest::addColumn<QString>("message");

    QTest::newRow("missing coordinates")
        << replaced(R"("coordinates": [[[0, 0], [6, 0], [6, 6], [0, 6], [0, 0]]])", R"("coords": [])")
        << "hall" << "\"coordinates\" must be an array of rings";
    QTest::newRow("non-numeric coordinate")
        << replaced("[[[0, 0], [6, 0], [6, 6]", R"([[[0, 0], ["6", 0], [6, 6])")
        << "hall" << "position 2 of the outer ring must be [x, y]";
    QTest::newRow("position with one number")
        << replaced("[[[0, 0], [6, 0], [6, 6]", "[[[0, 0], [6], [6, 6]") << "hall" << "position 2";
    QTest::newRow("ring of 3 positions")
        << replaced("[[[0, 0], [6, 0], [6, 6], [0, 6], [0, 0]]]", "[[[0, 0], [6, 0], [0, 0]]]")
        << "hall" << "has 3 positions; a ring needs at least 4";
    QTest::newRow("hole")
        << replaced("[[[0, 0], [6, 0], [6, 6], [0, 6], [0, 0]]]",
                    "[[[0, 0], [6, 0], [6, 6], [0, 6], [0, 0]], [[1, 1], [2, 1], [2, 2], [1, 1]]]")
        << "hall" << "holes are not supported in version 1";
    QTest::newRow("not a polygon")
        << replaced(R"({"type": "Polygon", "coordinates": [[[0, 0])", R"({"type": "MultiPolygon", "coordinates": [[[0, 0])")
        << "hall" << "must be a Polygon, not \"MultiPolygon\"";
    QTest::newRow("no geometry")
        << replaced(R"("geometry": {"type": "Polygon", "coordinates": [[[6, 0])", R"("x": {"type": "Polygon", "coordinates": [[[6, 0])")
        << "room" << "\"geometry\" is missing";
    QTest::newRow("unknown kind")
        << replaced(R"("kind": "region", "name": "Room")", R"("kind": "room", "name": "Room")")
        << "room" << "unknown kind \"room\"";
    QTest::newRow("no kind")
        << replaced(R"("kind": "region", "name": "Room")", R"("name": "Room")") << "room" << "has no \"kind\"";
    QTest::newRow("feature without id")
        << replaced(R"("id": "room", )", "") << "features[1]" << "has no \"id\"";
    QTest::newRow("doorway of 3 positions")
        << replaced("[[6, 2], [6, 3]]", "[[6, 2], [6, 2.5], [6, 3]]") << "door" << "exactly 2 positions, not 3";
    QTest::newRow("doorway between one region")
        << replaced(R"(["hall", "room"])", R"(["hall"])") << "door" << "exactly two region ids";
    QTest::newRow("closed not a boolean")
        << replaced(R"("between": ["hall", "room"])", R"("between": ["hall", "room"], "closed": "yes")")
        << "door" << "\"closed\" must be true or false, not a string \"yes\"";
    QTest::newRow("robot_allowed a number")
        << replaced(R"("class": "private")", R"("class": "private", "robot_allowed": 0)")
        << "room" << "\"robot_allowed\" must be true or false, not a number 0";
    QTest::newRow("class a number")
        << replaced(R"("class": "private")", R"("class": 7)") << "room" << "\"class\" must be a string";
    QTest::newRow("quiet time")
        << replaced(R"("class": "private")", R"("class": "private", "robot_quiet": [{"start": "22:00", "end": "7:00"}])")
        << "room" << "\"end\" is \"7:00\"; a time is \"HH:MM\" or \"HH:MM:SS\"";
    QTest::newRow("quiet not an array")
        << replaced(R"("class": "private")", R"("class": "private", "robot_quiet": {"start": "22:00"})")
        << "room" << "\"robot_quiet\" must be an array";
    QTest::newRow("time without colon")
        << replaced(R"("start": "08:00")", R"("start": "0800")") << "r01" << "\"start\" is \"0800\"";
    QTest::newRow("time 25:00")
        << replaced(R"("end": "09:00")", R"("end": "25:00")") << "r01" << "\"end\" is \"25:00\"";
    QTest::newRow("time 12:60")
        << replaced(R"("end": "09:00")", R"("end": "12:60")") << "r01" << "\"end\" is \"12:60\"";
    QTest::newRow("time a number")
        << replaced(R"("end": "09:00")", R"("end": 900)") << "r01" << "\"end\" is 900";
    QTest::newRow("missing start")
        << replaced(R"("start": "08:00", )", "") << "r01" << "\"start\" is missing";
    QTest::newRow("unknown weekday")
        << replaced(R"(["mon"])", R"(["mon", "monday"])") << "r01" << "\"monday\" is not a weekday";
    QTest::newRow("bad date")
        << replaced(R"("days": ["mon"])", R"("date": "2023-02-30")") << "r01" << "\"date\" is \"2023-02-30\"";
    QTest::newRow("days and date")
        << replaced(R"("days": ["mon"])", R"("days": ["mon"], "date": "2024-01-01")") << "r01" << "both \"days\" and \"date\"";
    QTest::newRow("bad absence date")
        << replaced(R"("to": "2024-01-05")", R"("to": "5.1.2024")") << "r01" << "\"to\" is \"5.1.2024\"";
    QTest::newRow("speed a string")
        << replaced(R"("speed": 0.15)", R"("speed": "slow")") << "r01" << "\"speed\" must be a number, not a string \"slow\"";
    QTest::newRow("available a string")
        << replaced(R"("available": true)", R"("available": "true")") << "r01" << "\"available\" must be true or false";
    QTest::newRow("schedule an object")
        << replaced(R"("schedule": [{)", R"("schedule": {"x": [{)").replace(R"(["mon"]}],)", R"(["mon"]}]},)")
        << "r01" << "\"schedule\" must be an array, not an object";
    QTest::newRow("resident without id")
        << replaced(R"("id": "r01", )", "") << "residents[0]" << "has no \"id\"";
    QTest::newRow("dt a string")
        << replaced(R"("dt": 10)", R"("dt": "ten")") << "musb.parameters.dt" << "\"dt\" must be a number";
    QTest::newRow("cooldown not whole")
        << replaced(R"("cooldown": 4)", R"("cooldown": 2.5)") << "musb.parameters.cooldown" << "whole number";
    QTest::newRow("learned_min_days not whole")
        << replaced(R"("cooldown": 4)", R"("cooldown": 4, "learned_min_days": 2.5)") << "musb.parameters.learned_min_days"
        << "\"learned_min_days\" must be a whole number, not 2.5";
    QTest::newRow("h_drives a string")
        << replaced(R"("cooldown": 4)", R"("cooldown": 4, "h_drives": "on")") << "musb.parameters.h_drives"
        << "\"h_drives\" must be true or false";
    QTest::newRow("robot speed a string")
        << replaced(R"("speed": 0.6)", R"("speed": "fast")") << "musb.robot.speed" << "\"speed\" must be a number";
    QTest::newRow("robot an array")
        << replaced(R"("robot": {"speed": 0.6, "sensing_range": 1.8, "start_region": "hall"})", R"("robot": [])")
        << "musb.robot" << "\"robot\" must be an object, not an array";
    QTest::newRow("class without weight")
        << replaced(R"("spare_time_weight": 0.4)", R"("weight": 0.4)") << "common" << "\"spare_time_weight\" is missing";
    QTest::newRow("private a string")
        << replaced(R"("private": true)", R"("private": "yes")") << "private" << "\"private\" must be true or false";
    QTest::newRow("own_room_weight null")
        << replaced(R"("own_room_weight": 0.4)", R"("own_room_weight": null)") << "musb.own_room_weight" << "not null";
    QTest::newRow("features an object")
        << replaced(R"("features": [)", R"("features": {"x": [)").replace("]]}}\n  ],", "]]}}\n  ]},")
        << "features" << "\"features\" must be an array";
}

void TestHomeFile::parseFault()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, feature);
    QFETCH(QString, message);
    QVERIFY2(QJsonDocument::fromJson(json).isObject(), "test bug: the case is not JSON");
    const LoadResult r = parseHome(json);
    QVERIFY2(r.document.has_value(), "a feature-level fault must still give a document");
    QVERIFY2(hasFault(r.issues, feature, message), qPrintable(describe(r.issues)));
    QVERIFY(!r.ok());
    // The message names the feature (or, for a member path, the member), so that a line on its
    // own is clear.
    for (const Issue &i : r.issues) {
        const QString text = QString::fromStdString(i.message);
        const QString named = QString::fromStdString(i.feature).section(u'[', 0, 0);
        QVERIFY2(text.contains(named) || text.contains(u'"' + named.section(u'.', -1) + u'"'),
                 qPrintable(describe({i})));
    }
}

void TestHomeFile::severalFaultsAreAllReported()
{
    QByteArray json = base();
    json.replace(R"("dt": 10)", R"("dt": "ten")")
        .replace(R"("kind": "region", "name": "Room")", R"("kind": "room", "name": "Room")")
        .replace("[[6, 2], [6, 3]]", "[[6, 2], [\"x\", 3]]")
        .replace(R"("end": "09:00")", R"("end": "9 o'clock")")
        .replace(R"("speed": 0.15)", R"("speed": "slow")")
        .replace(R"(["mon"])", R"(["funday"])");
    const LoadResult r = parseHome(json);
    QVERIFY(r.document);
    QCOMPARE(r.issues.size(), size_t(6));
    QVERIFY(hasFault(r.issues, "musb.parameters.dt", "number"));
    QVERIFY(hasFault(r.issues, "room", "unknown kind"));
    QVERIFY(hasFault(r.issues, "door", "position 2 of the LineString"));
    QVERIFY(hasFault(r.issues, "r01", "9 o'clock"));
    QVERIFY(hasFault(r.issues, "r01", "slow"));
    QVERIFY(hasFault(r.issues, "r01", "funday"));
    // What could be read is there for validation: the hall, the doorway (without geometry), r01.
    QCOMPARE(r.document->home.regions.size(), size_t(1));
    QCOMPARE(r.document->home.doorways.size(), size_t(1));
    QCOMPARE(r.document->home.residents.size(), size_t(1));
    QCOMPARE(r.document->home.residents[0].speed, 0.15);
}

void TestHomeFile::fileFault_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("feature");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << "" << "the file is empty";
    QTest::newRow("only spaces") << QByteArray(" \n\t ") << "" << "the file is empty";
    QByteArray binary;
    for (int i = 0; i < 4096; ++i)
        binary.append(char((i * 7919 + 13) % 256));
    QTest::newRow("binary") << binary << "" << "not valid JSON";
    QTest::newRow("NUL bytes") << QByteArray(64, '\0') << "" << "not valid JSON";
    QTest::newRow("top-level array") << QByteArray("[1, 2]") << "" << "the top level is an array";
    QTest::newRow("a string") << QByteArray("\"home\"") << "" << "not valid JSON";
    QTest::newRow("not a FeatureCollection") << replaced(R"("type": "FeatureCollection")", R"("type": "Feature")")
                                             << "type" << "not a GeoJSON FeatureCollection: \"type\" is \"Feature\"";
    QTest::newRow("plain GeoJSON")
        << QByteArray(R"({"type": "FeatureCollection", "features": []})") << "musb" << "no member \"musb\"";
    QTest::newRow("wrong format") << replaced(R"("musb-home")", R"("qgis-project")") << "musb.format"
                                  << "musb.format is \"qgis-project\"; it must be \"musb-home\"";
    QTest::newRow("version 2") << replaced(R"("version": 1)", R"("version": 2)") << "musb.version"
                               << "musb.version 2 is not supported; this program reads version 1";
    QTest::newRow("version missing") << replaced(R"("version": 1, )", "") << "musb.version" << "musb.version is missing";
}

void TestHomeFile::fileFault()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, feature);
    QFETCH(QString, message);
    const LoadResult r = parseHome(json);
    QVERIFY(!r.document);
    QCOMPARE(r.issues.size(), size_t(1));
    QVERIFY2(hasFault(r.issues, feature, message), qPrintable(describe(r.issues)));
}

void TestHomeFile::truncatedFileGivesLineAndColumn()
{
    // Cut the base file inside r01's first schedule item: the parser runs off the end of line 23.
    const QByteArray whole = base();
    const qsizetype cut = whole.indexOf(R"("title": "Breakfast")");
    QVERIFY(cut > 0);
    const QByteArray truncated = whole.left(cut);
    const qsizetype lastNewline = truncated.lastIndexOf('\n');
    const int line = int(truncated.count('\n')) + 1;
    const int column = int(truncated.size() - lastNewline); // one past the last character
    QCOMPARE(line, 23); // hand-counted in kBase
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("truncated.json"));
    QVERIFY(writeAll(path, truncated));
    const LoadResult r = loadHomeFile(path);
    QVERIFY(!r.document);
    QCOMPARE(r.issues.size(), size_t(1));
    const QString message = QString::fromStdString(r.issues[0].message);
    QVERIFY2(message.contains(QStringLiteral("not valid JSON")), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("at line %1, column %2").arg(line).arg(column)), qPrintable(message));
}

void TestHomeFile::oversizedFileIsRefused()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("huge.json"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.write(base()) > 0);
        QVERIFY(f.resize(65LL * 1024 * 1024)); // 65 MiB: the base file, then zeros
    }
    const LoadResult r = loadHomeFile(path);
    QVERIFY(!r.document);
    QCOMPARE(r.issues.size(), size_t(1));
    QVERIFY2(hasFault(r.issues, "", "65.0 MiB; home files over 64 MiB are refused"), qPrintable(describe(r.issues)));
    // The same limit holds for bytes handed over directly.
    const LoadResult direct = parseHome(QByteArray(65 * 1024 * 1024, ' '));
    QVERIFY(!direct.document);
    QVERIFY(hasFault(direct.issues, "", "over 64 MiB"));

    const LoadResult missing = loadHomeFile(dir.filePath(QStringLiteral("nowhere.json")));
    QVERIFY(!missing.document);
    QVERIFY2(hasFault(missing.issues, "", "cannot read the home file"), qPrintable(describe(missing.issues)));
    const LoadResult folder = loadHomeFile(dir.path());
    QVERIFY(!folder.document);
    QVERIFY(hasFault(folder.issues, "", "it is a folder"));
}

void TestHomeFile::failedSaveLeavesOldFile_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("read-only folder") << "read-only";
    QTest::newRow("path is a folder") << "folder";
    QTest::newRow("parent is a file") << "parent-file";
}

void TestHomeFile::failedSaveLeavesOldFile()
{
    QFETCH(QString, kind);
    const LoadResult loaded = parseHome(base());
    QVERIFY(loaded.ok());
    QTemporaryDir dir;
    const QByteArray old = "{\"old\": true}\n";
    const QString oldFile = dir.filePath(QStringLiteral("home.json"));
    QVERIFY(writeAll(oldFile, old));
    QString target;
    if (kind == QLatin1String("read-only")) {
        if (::geteuid() == 0)
            QSKIP("root may write into read-only folders; failedWriteLeavesOldFile covers the failure as root");
        target = oldFile;
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
    } else if (kind == QLatin1String("folder")) {
        target = dir.filePath(QStringLiteral("sub"));
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("sub")));
        QVERIFY(writeAll(target + QStringLiteral("/inside.json"), old));
    } else {
        target = oldFile + QStringLiteral("/home.json");
    }
    QString error;
    const bool saved = saveHomeFile(*loaded.document, target, &error);
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QVERIFY(!saved);
    QVERIFY2(error.startsWith(QStringLiteral("cannot save ") + target + QStringLiteral(": ")), qPrintable(error));
    QVERIFY(error.size() > QStringLiteral("cannot save : ").size() + target.size());
    QCOMPARE(readAll(oldFile), old);
    if (kind == QLatin1String("folder"))
        QCOMPARE(readAll(target + QStringLiteral("/inside.json")), old);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("home.json")}); // no temp left
}

void TestHomeFile::failedWriteLeavesOldFile()
{
    // A write that fails half-way (the file-size limit, which binds root too) must not touch the
    // old file: QSaveFile writes a temporary file and renames it only on success.
    const LoadResult loaded = loadHomeFile(kDefaultHome);
    QVERIFY(loaded.ok());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("home.json"));
    const QByteArray old = base();
    QVERIFY(writeAll(path, old));

    rlimit before{};
    QVERIFY(::getrlimit(RLIMIT_FSIZE, &before) == 0);
    rlimit small = before;
    small.rlim_cur = 4096;
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    QString error;
    const bool saved = saveHomeFile(*loaded.document, path, &error);
    ::setrlimit(RLIMIT_FSIZE, &before);
    std::signal(SIGXFSZ, oldHandler);

    QVERIFY(!saved);
    QVERIFY2(error.startsWith(QStringLiteral("cannot save ")), qPrintable(error));
    QCOMPARE(readAll(path), old);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("home.json")});
}

void TestHomeFile::defaultHomeLoadsClean()
{
    const LoadResult r = loadHomeFile(kDefaultHome);
    QVERIFY2(r.ok() && r.issues.empty(), qPrintable(describe(r.issues)));
    const Issues check = checkHome(*r.document);
    QVERIFY2(check.empty(), qPrintable(describe(check))); // no errors and no warnings
    const Home &home = r.document->home;

    int privateRooms = 0;
    for (const Region &region : home.regions)
        privateRooms += region.classId == "private";
    QCOMPARE(privateRooms, 25);
    for (const char *id : {"dining", "games", "tv", "garden", "nurse", "visit", "shower-1", "shower-2", "c01"})
        QVERIFY2(home.findRegion(id), id);
    for (const Region &region : home.regions)
        QVERIFY2(!region.name.empty(), region.id.c_str());
    QCOMPARE(home.robotStartRegion, std::string("games"));
    QCOMPARE(home.residents.size(), size_t(25));
    for (int i = 1; i <= 25; ++i) {
        const std::string n = (i < 10 ? "0" : "") + std::to_string(i);
        const Resident *p = home.findResident("r" + n);
        QVERIFY2(p, n.c_str());
        QCOMPARE(p->room, "p" + n);
        QVERIFY(!p->name.empty());
    }
}

void TestHomeFile::defaultHomeMirrorsTable1()
{
    const LoadResult r = loadHomeFile(kDefaultHome);
    QVERIFY(r.ok());
    const Home &home = r.document->home;
    // Table 1: common 0.35, corridors 0.05, own room 0.4, the rest 0.2 split over the six other
    // classes (other private rooms, dining, garden, nurse, visit, shower): 0.2 / 6 each.
    const double other = 0.2 / 6;
    const std::map<std::string, double> expected{{"common", 0.35}, {"corridor", 0.05}, {"private", other},
                                                 {"dining", other}, {"garden", other}, {"nurse", other},
                                                 {"visit", other}, {"shower", other}};
    QCOMPARE(home.classes.size(), expected.size());
    double sum = home.ownRoomWeight;
    for (const RoomClass &c : home.classes) {
        QVERIFY2(expected.count(c.id), c.id.c_str());
        QVERIFY(std::abs(c.spareTimeWeight - expected.at(c.id)) < 1e-15);
        QCOMPARE(c.isPrivate, c.id == "private");
        QVERIFY(QRegularExpression(QStringLiteral("^#[0-9a-f]{6}$")).match(QString::fromStdString(c.color)).hasMatch());
        sum += c.spareTimeWeight;
    }
    QCOMPARE(home.ownRoomWeight, 0.4);
    QVERIFY(std::abs(sum - 1.0) < 1e-12);
    QCOMPARE(home.findRegion("games")->classId, std::string("common"));
    QCOMPARE(home.findRegion("tv")->classId, std::string("common"));
}

void TestHomeFile::defaultHomeIsTheGeneratorsOutput()
{
    // The checked-in file is `musb-generate default --seed 1`; regenerate it after changing the generator.
    const QByteArray generated = serializeHome(documentFor(generateDefaultHome(1)));
    QVERIFY2(generated == readAll(kDefaultHome),
             "floorplans/default-home.json is stale: run musb-generate default --seed 1 --output floorplans/default-home.json");
    const LoadResult r = parseHome(generated);
    QVERIFY(r.ok());
    const auto diff = documentDifference(documentFor(generateDefaultHome(1)), *r.document);
    QVERIFY2(!diff, qPrintable(diff.value_or(QString())));
}

QTEST_GUILESS_MAIN(TestHomeFile)
#include "tst_homefile.moc"
