// The editable document and its undo commands: each edit undoes exactly, drags merge into one
// step, a step that changes nothing disappears, renames follow every reference, unknown members
// follow their items, and schedule conflicts are found on the dates items share.

#include "editing/addappointment.h"
#include "editing/additem.h"
#include "editing/changeevent.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "editing/removeappointment.h"
#include "editing/removefeatures.h"
#include "editing/renameregion.h"
#include "document/scheduleconflict.h"

#include <QSignalSpy>
#include <QTest>

using namespace musb;
using namespace musb::doc;

Q_DECLARE_METATYPE(musb::doc::ChangeEvent)
Q_DECLARE_METATYPE(musb::ScheduleItem)

namespace {

Region square(const char *id, double x0, double y0, double side)
{
    Region r;
    r.id = id;
    r.classId = "common";
    r.polygon.outer() = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}, {x0, y0}};
    return r;
}

HomeDocument home()
{
    HomeDocument d;
    d.home.classes = {{"common", "Common", 0.35, false, ""}, {"private", "Private", 0.05, true, ""}};
    d.home.regions = {square("a", 0, 0, 4), square("b", 4, 0, 4)};
    Doorway door;
    door.id = "door-ab";
    door.between[0] = "a";
    door.between[1] = "b";
    door.a = Point(4, 1);
    door.b = Point(4, 2);
    d.home.doorways = {door};
    d.home.robotStartRegion = "a";
    Resident r;
    r.id = "r01";
    r.name = "Alice";
    r.room = "a";
    ScheduleItem breakfast;
    breakfast.start = 8 * 3600;
    breakfast.end = 9 * 3600;
    breakfast.region = "a";
    breakfast.title = "Breakfast";
    ScheduleItem lunch = breakfast;
    lunch.start = 12 * 3600;
    lunch.end = 13 * 3600;
    lunch.title = "Lunch";
    r.schedule = {breakfast, lunch};
    d.home.residents = {r};
    d.extraFeature.insert(QStringLiteral("a"), QJsonObject{{QStringLiteral("x-colour"), QStringLiteral("red")}});
    d.extraScheduleItem.insert(QStringLiteral("r01#1"), QJsonObject{{QStringLiteral("x-note"), QStringLiteral("lunch")}});
    return d;
}

ScheduleItem at(double start, double end, std::vector<Weekday> days = {}, std::optional<Date> date = {})
{
    ScheduleItem i;
    i.start = start * 3600;
    i.end = end * 3600;
    i.region = "a";
    i.title = "Trial";
    i.days = std::move(days);
    i.date = date;
    return i;
}

} // namespace

class TestEditorDocument : public QObject
{
    Q_OBJECT

private slots:
    void dragMergesIntoOneStep()
    {
        EditorDocument doc;
        doc.reset(home());
        const int key = FeatureEdit::newMergeKey();
        for (int i = 1; i <= 3; ++i) {
            Region a = doc.home().regions[0];
            a.polygon.outer()[2] = Point(4 + 0.1 * i, 4);
            doc.undoStack()->push(new MoveVertices(&doc, QStringLiteral("move"), {{0, a}}, {}, key));
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.home().regions[0].polygon.outer()[2].x(), 4.3);
        QVERIFY(doc.isModified());
        doc.undoStack()->undo();
        QCOMPARE(doc.home().regions[0].polygon.outer()[2].x(), 4.0);
        QVERIFY(!doc.isModified());
    }

    void mergeBackToStartIsObsolete()
    {
        EditorDocument doc;
        doc.reset(home());
        const int key = FeatureEdit::newMergeKey();
        Region moved = doc.home().regions[0];
        moved.polygon.outer()[1] = Point(5, 0);
        doc.undoStack()->push(new MoveVertices(&doc, QStringLiteral("move"), {{0, moved}}, {}, key));
        doc.undoStack()->push(new MoveVertices(&doc, QStringLiteral("move"), {{0, home().home.regions[0]}}, {}, key));
        QCOMPARE(doc.undoStack()->count(), 0);
        QCOMPARE(doc.home().regions[0].polygon.outer()[1].x(), 4.0);
        QVERIFY(!doc.isModified());
    }

    void removeRegionTakesItsDoorwaysAndUndoRestoresOrder()
    {
        EditorDocument doc;
        doc.reset(home());
        qRegisterMetaType<ChangeEvent>();
        QSignalSpy changed(&doc, &EditorDocument::changed);
        doc.undoStack()->push(new RemoveFeatures(&doc, {0}, {}));
        QCOMPARE(doc.home().regions.size(), size_t(1));
        QVERIFY(doc.home().doorways.empty());
        QVERIFY(changed.count() >= 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.home().regions[0].id, std::string("a"));
        QCOMPARE(doc.home().regions[1].id, std::string("b"));
        QCOMPARE(doc.home().doorways.size(), size_t(1));
    }

    void renameFollowsEveryReference()
    {
        EditorDocument doc;
        doc.reset(home());
        doc.undoStack()->push(new RenameRegion(&doc, QStringLiteral("a"), QStringLiteral("p101")));
        const Home &h = doc.home();
        QCOMPARE(h.regions[0].id, std::string("p101"));
        QCOMPARE(h.doorways[0].between[0], std::string("p101"));
        QCOMPARE(h.residents[0].room, std::string("p101"));
        QCOMPARE(h.residents[0].schedule[0].region, std::string("p101"));
        QCOMPARE(h.robotStartRegion, std::string("p101"));
        QVERIFY(doc.document().extraFeature.contains(QStringLiteral("p101")));
        doc.undoStack()->undo();
        QCOMPARE(doc.home().residents[0].room, std::string("a"));
        QVERIFY(doc.document().extraFeature.contains(QStringLiteral("a")));
    }

    void unknownMembersFollowScheduleItems()
    {
        EditorDocument doc;
        doc.reset(home());
        doc.undoStack()->push(new RemoveAppointment(&doc, 0, 0)); // Breakfast: Lunch becomes #0
        QCOMPARE(doc.document().extraScheduleItem.value(QStringLiteral("r01#0")).value(QStringLiteral("x-note")).toString(),
                 QStringLiteral("lunch"));
        QVERIFY(!doc.document().extraScheduleItem.contains(QStringLiteral("r01#1")));
        doc.undoStack()->undo();
        QVERIFY(!doc.document().extraScheduleItem.contains(QStringLiteral("r01#0")));
        QCOMPARE(doc.home().residents[0].schedule[1].title, std::string("Lunch"));
        QVERIFY(doc.document().extraScheduleItem.contains(QStringLiteral("r01#1")));
    }

    void uniqueIds()
    {
        EditorDocument doc;
        doc.reset(home());
        QCOMPARE(doc.uniqueFeatureId(QStringLiteral("room-")), QStringLiteral("room-1"));
        doc.undoStack()->push(new AddRegion(&doc, square("room-1", 10, 0, 2)));
        QCOMPARE(doc.uniqueFeatureId(QStringLiteral("room-")), QStringLiteral("room-2"));
        QCOMPARE(doc.uniqueResidentId(QStringLiteral("r0")), QStringLiteral("r02"));
    }

    void conflicts_data()
    {
        QTest::addColumn<ScheduleItem>("candidate");
        QTest::addColumn<bool>("refused");
        // Against Breakfast 08–09 daily and Lunch 12–13 daily.
        QTest::newRow("free slot") << at(10, 11) << false;
        QTest::newRow("touching ends") << at(9, 12) << false;
        QTest::newRow("inside breakfast") << at(8.5, 8.75) << true;
        QTest::newRow("over lunch") << at(11, 14) << true;
        QTest::newRow("weekday item over lunch") << at(12.5, 13.5, {Weekday::Sat}) << true;
        QTest::newRow("dated item over lunch") << at(12.5, 13.5, {}, Date{2026, 3, 1}) << true;
        QTest::newRow("end before start") << at(10, 9) << true;
        QTest::newRow("past midnight") << at(23, 25) << true;
    }

    void conflicts()
    {
        QFETCH(ScheduleItem, candidate);
        QFETCH(bool, refused);
        const Resident r = home().home.residents[0];
        const auto reason = scheduleConflict(r, candidate);
        QCOMPARE(reason.has_value(), refused);
        if (reason && candidate.start < candidate.end && candidate.end <= 24 * 3600)
            QVERIFY2(reason->contains(QStringLiteral("Breakfast")) || reason->contains(QStringLiteral("Lunch")), qPrintable(*reason));
    }

    void weekdaysAndDatesOnlyClashWhenTheyShareADay()
    {
        Resident r = home().home.residents[0];
        r.schedule = {at(10, 11, {Weekday::Mon, Weekday::Thu})};
        QVERIFY(!scheduleConflict(r, at(10, 11, {Weekday::Tue})));
        QVERIFY(scheduleConflict(r, at(10.5, 11.5, {Weekday::Thu})));
        QVERIFY(!scheduleConflict(r, at(10, 11, {}, Date{2026, 3, 3}))); // a Tuesday
        QVERIFY(scheduleConflict(r, at(10, 11, {}, Date{2026, 3, 5})));  // a Thursday
        QVERIFY(!scheduleConflict(r, at(10, 11, {Weekday::Mon}), 0));    // itself, being changed
        QCOMPARE(recurrenceText(r.schedule[0]), QStringLiteral("mon, thu"));
    }
};



QTEST_GUILESS_MAIN(TestEditorDocument)
#include "tst_editordocument.moc"
