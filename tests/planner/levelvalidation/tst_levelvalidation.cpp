// validate() on homes of several levels (SPEC §14): each fault of levels, lifts and stairs is one
// error naming its feature; overlap is checked within a level; an unreachable level is a warning.

#include "../../issuestext.h"
#include "../plannertesthomes.h"

#include "model/validation.h"

#include <QTest>

#include <functional>
#include <limits>

using namespace musb;
using namespace musb::test;

namespace {

/// Three levels, each a hall and a private room of the same plan; a lift stops in every hall,
/// stairs join the halls of L0 and L1; the robot starts in hall0. validate() finds nothing wrong.
Home threeFloors()
{
    Home h;
    h.name = "three floors";
    h.classes = standardClasses();
    h.levels = {{"L0", "Ground floor", 0, "ground.yaml"}, {"L1", "First floor", 3.2, ""}, {"L2", "Second floor", 6.4, ""}};
    for (int i = 0; i < 3; ++i) {
        const std::string n = std::to_string(i), level = "L" + n;
        Region hall = room("hall" + n, "corridor", 0, 0, 6, 4);
        Region own = room("room" + n, "private", 6, 0, 10, 4);
        hall.level = own.level = level;
        h.regions.push_back(hall);
        h.regions.push_back(own);
        Doorway d = doorway("door" + n, "hall" + n, "room" + n, {6, 1}, {6, 2});
        d.level = level;
        h.doorways.push_back(d);
        h.residents.push_back(resident("r" + n, "room" + n, {item(hm(8, 0), hm(9, 0), "hall0")}));
    }
    Connector lift;
    lift.id = "lift-a";
    lift.kind = Connector::Kind::Lift;
    lift.stops = {{"L0", "hall0", {1, 0.2}}, {"L1", "hall1", {1, 0.2}}, {"L2", "hall2", {1, 0.2}}};
    Connector stairs;
    stairs.id = "stairs-a";
    stairs.kind = Connector::Kind::Stairs;
    stairs.stops = {{"L0", "hall0", {5, 3.5}}, {"L1", "hall1", {5, 3.5}}};
    h.connectors = {lift, stairs};
    h.robotStartRegion = "hall0";
    return h;
}

Connector &lift(Home &h) { return h.connectors[0]; }
Connector &stairs(Home &h) { return h.connectors[1]; }

struct Fault
{
    const char *name;
    std::function<void(Home &)> apply;
    const char *feature;
    const char *message; ///< a substring of the message
};

const std::vector<Fault> &faults()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    static const std::vector<Fault> all = {
        {"a lift with one stop", [](Home &h) { lift(h).stops.resize(1); }, "lift-a", "has 1 stop; a lift needs at least two"},
        {"two stops on one level", [](Home &h) { lift(h).stops[2] = {"L1", "hall1", {1, 0.2}}; }, "lift-a",
         "two stops on level \"L1\""},
        {"a stop's region on another level", [](Home &h) { lift(h).stops[2].region = "hall1"; }, "lift-a",
         "stop 3 is on level \"L2\", but its region \"hall1\" is on level \"L1\""},
        {"a stop on an unknown level", [](Home &h) { lift(h).stops[2].level = "L9"; }, "lift-a",
         "stop 3 is on the unknown level \"L9\""},
        {"a stop naming an unknown region", [](Home &h) { stairs(h).stops[1].region = "attic"; }, "stairs-a",
         "names the unknown region \"attic\""},
        {"a door not within 0.5 m of its region", [](Home &h) { lift(h).stops[1].door = Point(1, -0.8); }, "lift-a",
         "stop 2's door (1, -0.8) is 0.80 m from its region \"hall1\"; it must be within 0.50 m"},
        {"a door that is not a number", [nan](Home &h) { lift(h).stops[0].door = Point(nan, 0); }, "lift-a",
         "not a finite number"},
        {"stairs with three stops", [](Home &h) { stairs(h).stops.push_back({"L2", "hall2", {5, 3.5}}); }, "stairs-a",
         "has 3 stops; a staircase has exactly two"},
        {"a negative ride time", [](Home &h) { lift(h).rideSecondsPerLevel = -5; }, "lift-a",
         "ride_seconds_per_level is -5 s"},
        {"a NaN wait", [nan](Home &h) { lift(h).meanWaitSeconds = nan; }, "lift-a", "mean_wait_seconds is NaN s"},
        {"negative stairs time", [](Home &h) { stairs(h).seconds = -1; }, "stairs-a", "seconds is -1 s"},
        {"an out_of_service window backwards", [](Home &h) { lift(h).outOfService = {{hm(3, 0), hm(2, 0)}}; }, "lift-a",
         "does not end after it starts"},
        {"a doorway across levels", [](Home &h) { h.doorways[1].between[1] = "room0"; }, "door1", "a doorway across levels"},
        {"a doorway not on its regions' level", [](Home &h) { h.doorways[1].level = "L2"; }, "door1",
         "is on level \"L2\", but its region \"hall1\" is on level \"L1\""},
        {"a region on an unknown level", [](Home &h) { h.regions[5].level = "L7"; }, "room2", "unknown level \"L7\""},
        {"a doorway on an unknown level", [](Home &h) { h.doorways[2].level = "L7"; }, "door2", "unknown level \"L7\""},
        {"two levels share an id", [](Home &h) { h.levels.push_back({"L1", "Roof", 9.6, ""}); }, "L1",
         "level id \"L1\" is used more than once"},
        {"a lift and a region share an id", [](Home &h) { lift(h).id = "hall1"; }, "hall1", "used by more than one feature"},
        {"overlap within a level",
         [](Home &h) {
             h.regions.push_back(room("nook1", "common", 0, 0, 2, 2));
             h.regions.back().level = "L1";
         },
         "hall1", "overlap by 4.00 m²"},
    };
    return all;
}

bool hasIssue(const Issues &issues, bool error, const std::string &feature, const std::string &text)
{
    return std::any_of(issues.begin(), issues.end(), [&](const Issue &i) {
        return i.isError() == error && i.feature == feature && i.message.find(text) != std::string::npos;
    });
}

} // namespace

class TestLevelValidation final : public QObject
{
    Q_OBJECT

private slots:
    void threeFloorsValidateCleanly()
    {
        const Issues issues = validate(threeFloors());
        QVERIFY2(issues.empty(), qPrintable(describe(issues)));
    }

    void regionsOfDifferentLevelsMayOverlapInPlan()
    {
        Home h = threeFloors();
        h.regions[2].polygon = rectangle(-1, -1, 6, 5); // hall1 covers hall0's plan and more
        h.connectors[0].stops[1].door = Point(-0.5, 0);
        const Issues issues = validate(h);
        QVERIFY2(!hasErrors(issues), qPrintable(describe(issues)));
    }

    void fault_data()
    {
        QTest::addColumn<int>("index");
        for (size_t i = 0; i < faults().size(); ++i)
            QTest::newRow(faults()[i].name) << int(i);
    }

    void fault()
    {
        QFETCH(int, index);
        const Fault &f = faults()[static_cast<size_t>(index)];
        Home h = threeFloors();
        f.apply(h);
        const Issues issues = validate(h);
        QVERIFY2(hasIssue(issues, true, f.feature, f.message), qPrintable(describe(issues)));
        // One fault, one error.
        const auto errors = std::count_if(issues.begin(), issues.end(), [](const Issue &i) { return i.isError(); });
        QVERIFY2(errors == 1, qPrintable(describe(issues)));
    }

    void aLevelTheRobotCannotReachIsAWarning_data()
    {
        QTest::addColumn<QString>("how");
        QTest::newRow("the lift is not for the robot") << "robot_allowed";
        QTest::newRow("only stairs lead there") << "stairs";
    }

    void aLevelTheRobotCannotReachIsAWarning()
    {
        QFETCH(QString, how);
        Home h = threeFloors();
        if (how == u"robot_allowed") {
            lift(h).robotAllowed = false;
        } else {
            lift(h).stops.pop_back(); // L2 unreached; L1 still by lift
            stairs(h).stops = {{"L1", "hall1", {5, 3.5}}, {"L2", "hall2", {5, 3.5}}};
        }
        const Issues issues = validate(h);
        QVERIFY2(!hasErrors(issues), qPrintable(describe(issues)));
        QVERIFY2(hasIssue(issues, false, "L2", "Level \"L2\" cannot be reached by the robot from \"hall0\""),
                 qPrintable(describe(issues)));
        QCOMPARE(hasIssue(issues, false, "L1", "cannot be reached"), how == u"robot_allowed");
    }

    void residentsTakeStairsAndLiftsForConnectivity()
    {
        Home h = threeFloors();
        h.connectors.pop_back(); // no stairs: the lift alone joins the levels
        const Issues issues = validate(h);
        QVERIFY2(issues.empty(), qPrintable(describe(issues)));
        h.connectors.clear(); // nothing joins them: the upper levels are cut off
        QVERIFY(hasIssue(validate(h), false, "hall1", "cut off"));
    }
};

QTEST_GUILESS_MAIN(TestLevelValidation)
#include "tst_levelvalidation.moc"
