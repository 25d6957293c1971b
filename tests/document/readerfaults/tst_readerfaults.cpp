// Every fault of the home file reader carries its template (IssueText), so that the studio can say
// it in its language, and its English is what musb printed before the templates.

#include "../../brokenhomes.h"
#include "../../issuestext.h"

#include "document/homefile.h"

#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::doc;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/homefile");

/// The first issue whose message is exactly `message` and whose feature is `feature`.
const Issue *find(const Issues &issues, const QString &feature, const QString &message)
{
    for (const Issue &i : issues)
        if (QString::fromStdString(i.feature) == feature && QString::fromStdString(i.message) == message)
            return &i;
    return nullptr;
}

/// The fault carries a template that says its message: text.english() is the message, byte for byte.
QString templateFault(const Issue &i)
{
    if (i.text.empty())
        return QStringLiteral("no template: ") + QString::fromStdString(i.message);
    if (i.text.english() != i.message)
        return QStringLiteral("template says \"%1\", message is \"%2\"")
            .arg(QString::fromStdString(i.text.english()), QString::fromStdString(i.message));
    return {};
}

} // namespace

class TestReaderFaults final : public QObject
{
    Q_OBJECT

private slots:
    void everyFaultHasItsTemplate_data();
    void everyFaultHasItsTemplate();
    void englishIsAsBefore_data();
    void englishIsAsBefore();
    void contextNamesTheFeature();
    void fileFaultsHaveTemplates();
};

void TestReaderFaults::everyFaultHasItsTemplate_data()
{
    QTest::addColumn<QByteArray>("json");
    const QList<test::BrokenHome> homes = test::brokenHomes(kData);
    QVERIFY(homes.size() > 60);
    for (const test::BrokenHome &h : homes)
        QTest::newRow(qPrintable(h.name)) << h.json;
}

void TestReaderFaults::everyFaultHasItsTemplate()
{
    QFETCH(QByteArray, json);
    const LoadResult r = parseHome(json);
    QVERIFY2(!r.issues.empty(), "the variant has no fault for the reader");
    for (const Issue &i : r.issues) {
        QVERIFY2(i.isError(), qPrintable(test::describe({i})));
        const QString problem = templateFault(i);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
}

void TestReaderFaults::englishIsAsBefore_data()
{
    // What musb validate printed for these variants before the faults had templates.
    QTest::addColumn<QString>("variant");
    QTest::addColumn<QString>("feature");
    QTest::addColumn<QString>("message");
    const auto row = [](const char *variant, const char *feature, const char *message) {
        QTest::addRow("%s: %s", variant, message) << QString::fromUtf8(variant) << QString::fromUtf8(feature)
                                                  << QString::fromUtf8(message);
    };
    row("empty", "", "the file is empty; a home file is a GeoJSON FeatureCollection");
    row("double-comma", "", "not valid JSON: unterminated object at line 2, column 11");
    row("top-array", "", "not a GeoJSON FeatureCollection: the top level is an array, not an object");
    row("type-long", "type", "not a GeoJSON FeatureCollection: \"type\" is \"FeatureCollectionFeatureCollectionFeatur…\"");
    row("format-wrong", "musb.format", "musb.format is \"musb-house\"; it must be \"musb-home\"");
    row("version-float", "musb.version", "musb.version 1.5 is not supported; this program reads version 1");
    row("class-items", "musb.room_classes[3]", "musb.room_classes[3] must be an object, not a number");
    row("class-items", "musb.room_classes[4]", "musb.room_classes[4] has no \"id\"");
    row("robot-members", "musb.robot.speed", "musb.robot: \"speed\" must be a number, not a string \"1\"");
    row("robot-members", "musb.robot.sensing_range", "musb.robot: \"sensing_range\" must be a number, not a boolean true");
    row("parameter-members", "musb.parameters.gamma", "musb.parameters: \"gamma\" must be a number, not an array");
    row("cooldown-huge", "musb.parameters.cooldown", "musb.parameters: \"cooldown\" must be a whole number, not 1e+07");
    row("level-items", "musb.levels[4]", "musb.levels[4] has no \"id\"");
    row("feature-items", "features[6]", "features[6] has no \"id\"; every region and doorway needs one");
    row("region-positions", "hall", "region \"hall\": position 2 of the outer ring must be [x, y] with two numbers, not [1]");
    row("region-positions", "hall", "region \"hall\": position 3 of the outer ring must be [x, y] with two numbers, not a string");
    row("region-holes", "room-a", "region \"room-a\": the polygon has 2 holes; holes are not supported in version 1");
    row("door-position", "door-b", "doorway \"door-b\": position 2 of the LineString must be [x, y] with two numbers, not [1,\"a\"]");
    row("lift-stop-items", "lift-a", "lift \"lift-a\", stop 2: must be an object {\"level\", \"region\"}, not a number");
    row("lift-doors-two", "lift-a", "lift \"lift-a\": the geometry has 2 positions for 3 stops; it needs one door per stop, in the order of \"stops\"");
    row("lift-out-of-service-items", "lift-a", "lift \"lift-a\", out_of_service window 2: \"start\" is \"x\"; a time is \"HH:MM\" or \"HH:MM:SS\" between 00:00 and 24:00");
    row("stairs-polygon", "stairs-a", "stairs \"stairs-a\": the geometry must be a LineString or MultiPoint of the two ends, not \"Polygon\"");
    row("resident-items", "residents[2]", "residents[2] must be an object, not a number");
    row("schedule-days-items", "r01", "resident \"r01\", schedule item 2 (Nap): 3 is not a weekday; use \"mon\", \"tue\", \"wed\", \"thu\", \"fri\", \"sat\" or \"sun\"");
    row("schedule-date-number", "r01", "resident \"r01\", schedule item 3 (Visit): \"date\" is 2.02401e+07; a date is \"YYYY-MM-DD\" and must exist in the calendar");
    row("absence-dates", "r01", "resident \"r01\", absence 2: \"to\" is 5; a date is \"YYYY-MM-DD\" and must exist in the calendar");
    row("quiet-items", "hall", "region \"hall\", robot_quiet window 1: must be an object {\"start\", \"end\"}, not a number");
}

void TestReaderFaults::englishIsAsBefore()
{
    QFETCH(QString, variant);
    QFETCH(QString, feature);
    QFETCH(QString, message);
    for (const test::BrokenHome &h : test::brokenHomes(kData)) {
        if (h.name != variant)
            continue;
        const LoadResult r = parseHome(h.json);
        const Issue *i = find(r.issues, feature, message);
        QVERIFY2(i, qPrintable(test::describe(r.issues)));
        QCOMPARE(QString::fromStdString(i->text.english()), message);
        return;
    }
    QFAIL("no such variant");
}

void TestReaderFaults::contextNamesTheFeature()
{
    // A fault inside a region begins with the region as a feature, not as words, so that the
    // studio can name it by its name; a value the user wrote stays as the file has it.
    for (const test::BrokenHome &h : test::brokenHomes(kData)) {
        if (h.name != QLatin1String("region-members"))
            continue;
        const LoadResult r = parseHome(h.json);
        const Issue *i = find(r.issues, QStringLiteral("hall"),
                              QStringLiteral("region \"hall\": \"name\" must be a string, not a number 3"));
        QVERIFY2(i, qPrintable(test::describe(r.issues)));
        QCOMPARE(i->text.args.size(), size_t(2));
        const IssueArg &where = i->text.args[0];
        QCOMPARE(where.kind, IssueArg::Kind::Text);
        QVERIFY(where.text);
        QCOMPARE(QString::fromUtf8(where.text->source), QStringLiteral("region %1"));
        QCOMPARE(where.text->args.at(0).kind, IssueArg::Kind::Feature);
        QCOMPARE(where.text->args.at(0).value, std::string("hall"));
        QVERIFY(where.text->args.at(0).quoted);
        const IssueArg &what = i->text.args[1];
        QCOMPARE(what.kind, IssueArg::Kind::Text);
        QCOMPARE(what.text->args.back().kind, IssueArg::Kind::Words);
        QCOMPARE(what.text->args.back().value, std::string("3"));
        return;
    }
    QFAIL("no variant region-members");
}

void TestReaderFaults::fileFaultsHaveTemplates()
{
    QTemporaryDir dir;
    const LoadResult folder = loadHomeFile(dir.path());
    const LoadResult missing = loadHomeFile(dir.filePath(QStringLiteral("nowhere.json")));
    const LoadResult huge = parseHome(QByteArray(65 * 1024 * 1024, ' '));
    const QString path = dir.filePath(QStringLiteral("huge.json"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(65LL * 1024 * 1024));
    }
    const LoadResult hugeFile = loadHomeFile(path);
    const std::pair<const LoadResult *, const char *> cases[] = {
        {&folder, "cannot read the home file: it is a folder"},
        {&missing, "cannot read the home file: No such file or directory"},
        {&huge, "the file is 65.0 MiB; home files over 64 MiB are refused"},
        {&hugeFile, "the file is 65.0 MiB; home files over 64 MiB are refused"},
    };
    for (const auto &[r, message] : cases) {
        QVERIFY(!r->document);
        QCOMPARE(r->issues.size(), size_t(1));
        QCOMPARE(QString::fromStdString(r->issues[0].message), QString::fromUtf8(message));
        const QString problem = templateFault(r->issues[0]);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }
}

QTEST_GUILESS_MAIN(TestReaderFaults)
#include "tst_readerfaults.moc"
