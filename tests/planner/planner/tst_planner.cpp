// The planner facade: plans that follow the transition system and Eq. 17–20, the query rules of
// SPEC §4/§10, waypoints and visits, and the speed targets (pre-computation, K = 15 × 720 steps).

#include "../plannertesthomes.h"

#include "model/error.h"
#include "planning/learnedbehaviour.h"
#include "planning/planner.h"

#include <QTest>

#include <algorithm>
#include <chrono>
#include <cmath>

using namespace musb;
using test::hm;

namespace {

Date tuesday() { return *Date::parse("2024-03-05"); }

Query query(std::vector<std::string> find, Seconds start, Seconds deadline, std::string from = {})
{
    Query q;
    q.find = std::move(find);
    q.start = start;
    q.deadline = deadline;
    q.from = std::move(from);
    q.date = tuesday();
    return q;
}

std::vector<std::string> firstResidents(const Home &home, size_t k)
{
    std::vector<std::string> ids;
    for (size_t i = 0; i < k && i < home.residents.size(); ++i)
        ids.push_back(home.residents[i].id);
    return ids;
}

/// The plan obeys Fig. 4: each sequence starts in s'_k with phase 0 and runs its phases in order to
/// its length (unless cut by the horizon); drives go to robot neighbours; region(α) is k, or l
/// from the crossing step on.
void checkTransitions(const Plan &plan, const Floor &floor)
{
    QCOMPARE(static_cast<int>(plan.actions.size()), plan.steps);
    RegionIndex at = plan.from;
    const PlannedAction *running = nullptr;
    for (const PlannedAction &a : plan.actions) {
        QVERIFY(std::abs(a.time - (plan.query.start + a.step * plan.dt)) < 1e-9);
        if (running) {
            QCOMPARE(a.kind, running->kind);
            QCOMPARE(a.phase, running->phase + 1);
            QCOMPARE(a.length, running->length);
            QCOMPARE(a.to, running->to);
        } else {
            QCOMPARE(a.phase, 0);
        }
        switch (a.kind) {
        case ActionKind::Rest:
            QCOMPARE(a.length, 1);
            QCOMPARE(a.region, at);
            break;
        case ActionKind::Search:
            QCOMPARE(a.length, floor.searchSteps(at));
            QCOMPARE(a.region, at);
            break;
        case ActionKind::Drive: {
            const DrivePath *d = floor.drive(at, a.to);
            QVERIFY2(d, "drives only between robot neighbours");
            QCOMPARE(a.length, d->steps);
            QCOMPARE(a.region, a.phase < d->crossSteps ? at : a.to);
            break;
        }
        }
        const bool done = a.phase + 1 == a.length;
        if (done && a.kind == ActionKind::Drive)
            at = a.to;
        running = done ? nullptr : &a;
    }
}

double discountedSum(const Plan &plan, double gamma)
{
    double sum = 0, discount = 1;
    for (const PlannedAction &a : plan.actions) {
        sum += discount * a.reward;
        discount *= gamma;
    }
    return sum;
}

double dist(const Point &a, const Point &b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

/// The point at arc length s along a polyline.
Point along(const Polyline &path, double s)
{
    for (size_t i = 1; i < path.size(); ++i) {
        const double leg = dist(path[i - 1], path[i]);
        if (s <= leg) {
            const double f = leg > 0 ? s / leg : 0;
            return Point(path[i - 1].x() + f * (path[i].x() - path[i - 1].x()),
                         path[i - 1].y() + f * (path[i].y() - path[i - 1].y()));
        }
        s -= leg;
    }
    return path.back();
}

} // namespace

class TestPlanner : public QObject
{
    Q_OBJECT

private slots:
    void seenJustNowDrawsThePlanThere_data();
    void seenJustNowDrawsThePlanThere();
    void unavailableResidentEarnsNothing();
    void seenAwayFromHerAppointmentSheSkippedIt();
    void rewardIsTheWeightedLikelihood();
    void rewardsFollowH();
    void hDrivesStopsTheDoorwayOscillation();
    void barredRoomIsNeverEnteredWhileBarred();
    void noPlanWhenEverythingIsBarred();
    void planFollowsTheTransitionSystem_data();
    void planFollowsTheTransitionSystem();
    void deterministic();
    void waypointsVisitsAndPositions();
    void queryErrors();
    void unreachableRoomWarns();
    void priorityAndAvailabilityShapes();
    void planTimeIsMeasured();
};

// A resident seen a moment ago in the far room, walking slowly, while the environment prior
// points at the own room: the plan goes there and earns most of its value there. Without h (cool-
// down 0) it drives straight there and searches; with h it still reaches it first and earns most there.
void TestPlanner::seenJustNowDrawsThePlanThere_data()
{
    QTest::addColumn<int>("cooldown");
    QTest::newRow("no h") << 0;
    QTest::newRow("cool-down 4") << 4;
}

void TestPlanner::seenJustNowDrawsThePlanThere()
{
    QFETCH(int, cooldown);
    Home home = test::rowHome({"common", "corridor", "private", "corridor", "corridor"});
    home.residents.push_back(test::resident("p", "r2", {}, 0.01));
    home.params.cooldown = cooldown;
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    // Σ γ^t R′ per region(α), and the first step in r4.
    const auto earnings = [&](const Plan &plan) {
        std::vector<double> by(5, 0.0);
        double discount = 1;
        for (const PlannedAction &a : plan.actions) {
            by[static_cast<size_t>(a.region)] += discount * a.reward;
            discount *= home.params.gamma;
        }
        return int(std::max_element(by.begin(), by.end()) - by.begin());
    };
    const auto firstIn = [](const Plan &plan, RegionIndex r) {
        for (const PlannedAction &a : plan.actions)
            if (a.region == r)
                return a.step;
        return 1 << 20;
    };
    Query q = query({"p"}, hm(14, 0), hm(14, 10));
    const Plan unseen = planner.plan(q);
    QVERIFY(earnings(unseen) != 4);
    q.seen = {{"p", "r4", double(hm(14, 0))}};
    const Plan seen = planner.plan(q);
    QCOMPARE(earnings(seen), 4);
    QVERIFY(firstIn(seen, 4) < firstIn(unseen, 4));
    if (cooldown == 0) {
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(seen.actions[static_cast<size_t>(i)].kind, ActionKind::Drive); // straight there
            QCOMPARE(seen.actions[static_cast<size_t>(i)].to, i + 1);
        }
        QCOMPARE(seen.actions[4].kind, ActionKind::Search);
        QCOMPARE(seen.actions[4].region, 4);
    }
}

// A sighting during an appointment not to be disturbed meets her unavailable in its room (and
// on her way there, the first minutes), available anywhere else later on: she skipped it.
void TestPlanner::seenAwayFromHerAppointmentSheSkippedIt()
{
    Home home = test::rowHome({"common", "corridor", "private"});
    home.residents.push_back(test::resident("p", "r2", {test::item(hm(14, 0), hm(14, 30), "r2", false)}));
    const Precomputation pre(home, tuesday());
    const RegionIndex room = pre.floor().indexOf("r2"), away = pre.floor().indexOf("r0");
    QVERIFY(pre.availableWhenSeen(0, hm(13, 50), room)); // before it: free wherever she is
    QVERIFY(!pre.availableWhenSeen(0, hm(14, 10), room)); // in it
    QVERIFY(!pre.availableWhenSeen(0, hm(14, 2), away));  // still on her way, perhaps
    QVERIFY(pre.availableWhenSeen(0, hm(14, 10), away));  // elsewhere: she skipped it
    QVERIFY(pre.availableWhenSeen(0, hm(14, 30), room));  // over
    QCOMPARE(pre.availability(0, hm(14, 10)), 0.0);        // β of the schedule is unchanged
}

// While the only queried resident must not be disturbed, r = 0 everywhere, so every reward is 0.
void TestPlanner::unavailableResidentEarnsNothing()
{
    Home home = test::rowHome({"common", "corridor", "private"});
    home.residents.push_back(test::resident("p", "r2", {test::item(hm(14, 0), hm(14, 5), "r2", false)}));
    home.residents.push_back(test::resident("q", "r0"));
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Plan plan = planner.plan(query({"p"}, hm(14, 0), hm(14, 10)));
    QCOMPARE(plan.steps, 60);
    for (int i = 0; i < 60; ++i) {
        const bool busy = i < 30;
        QCOMPARE(plan.availability(0, i), busy ? 0.0 : 1.0);
        QCOMPARE(plan.priority(0, i), busy ? 0.0 : 1.0);
        if (busy) {
            QCOMPARE(plan.regionLikelihood.row(i).cwiseAbs().maxCoeff(), 0.0);
            QCOMPARE(plan.actions[static_cast<size_t>(i)].reward, 0.0);
        } else {
            QVERIFY(std::abs(plan.regionLikelihood.row(i).sum() - 1) < 1e-12);
        }
    }
    // With q queried as well, q takes every busy step of p: π_q = 1 there, π_p = 0.
    const Plan both = planner.plan(query({"p", "q"}, hm(14, 0), hm(14, 10)));
    for (int i = 0; i < 30; ++i) {
        QCOMPARE(both.priority(0, i), 0.0);
        QCOMPARE(both.priority(1, i), 1.0);
    }
}

// r(R, t_i) = Σ_p π_p β_p L(p, R, t_i) with L from Precomputation::likelihood (Eq. 17).
void TestPlanner::rewardIsTheWeightedLikelihood()
{
    const Home home = test::corridorHome(5, 10);
    LearnedBehaviour learned(20, 300);
    learned.update("r02", std::vector<LearnedBehaviour::Observation>{{hm(13, 42), 3}}, 0.1);
    const Precomputation pre(home, tuesday(), &learned);
    Planner planner(pre);
    Query q = query({"r00", "r02", "r05", "r07"}, hm(13, 30), hm(14, 30));
    q.seen = {{"r05", "c3", double(hm(13, 20))}};
    const Plan plan = planner.plan(q);
    for (int i = 0; i < plan.steps; i += 7) {
        const Seconds t = plan.query.start + i * plan.dt;
        Vector expected = Vector::Zero(20);
        for (size_t k = 0; k < plan.residents.size(); ++k)
            expected += plan.priority(static_cast<Eigen::Index>(k), i) * plan.availability(static_cast<Eigen::Index>(k), i) *
                        pre.likelihood(plan.residents[k], t, q.seen).combined;
        QVERIFY((plan.regionLikelihood.row(i).transpose() - expected).cwiseAbs().maxCoeff() < 1e-12);
    }
    // And the reward of each step is δ(α)·r(region(α), t) or 0 (h).
    const Floor &floor = pre.floor();
    for (const PlannedAction &a : plan.actions) {
        const double r = plan.regionLikelihood(a.step, a.region) / floor.area(a.region);
        const double delta = a.kind == ActionKind::Search ? 1 : a.kind == ActionKind::Rest ? home.params.a : home.params.b;
        QVERIFY(a.reward == 0 || std::abs(a.reward - delta * r) <= 1e-15 * delta * r);
    }
    QVERIFY(std::abs(plan.value - discountedSum(plan, home.params.gamma)) <= 1e-9 * std::abs(plan.value));
}

// Eq. 20 in a real plan: a rest or search step earns 0 exactly when its room is among the next
// `cooldown` search starts of the rest of the plan, and earns δ·r otherwise. (The backward-induction
// test shows by hand that the earlier of two searches earns nothing.)
void TestPlanner::rewardsFollowH()
{
    Home home = test::rowHome({"common", "private"});
    home.residents.push_back(test::resident("p", "r1"));
    home.params.hDrives = true;
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    Query q = query({"p"}, hm(14, 0), hm(14, 30));
    const Plan plan = planner.plan(q);
    const int cooldown = home.params.cooldown;
    int zeroed = 0;
    for (size_t i = 0; i < plan.actions.size(); ++i) {
        const PlannedAction &a = plan.actions[i];
        if (a.kind == ActionKind::Drive)
            continue;
        std::vector<int> next;
        for (size_t u = i + 1; u < plan.actions.size() && int(next.size()) < cooldown; ++u)
            if (plan.actions[u].kind == ActionKind::Search && plan.actions[u].phase == 0)
                next.push_back(plan.actions[u].region);
        const bool h0 = std::find(next.begin(), next.end(), a.region) != next.end();
        if (h0)
            QCOMPARE(a.reward, 0.0);
        else
            QVERIFY(a.reward > 0);
        zeroed += h0;
    }
    QVERIFY(std::abs(plan.value - discountedSum(plan, home.params.gamma)) <= 1e-9 * plan.value);
    qInfo("two rooms, 180 steps: %d rest/search steps zeroed by h", zeroed);
}

// SPEC §6: with the literal paper (h for rest and search only) a plan on two rooms earns most by
// driving back and forth through the doorway (b > a); with h for drives it does not.
void TestPlanner::hDrivesStopsTheDoorwayOscillation()
{
    Home home = test::rowHome({"common", "private"});
    home.residents.push_back(test::resident("p", "r1"));
    const auto entries = [](const Plan &plan) {
        int n = 0;
        for (const PlannedAction &a : plan.actions)
            n += a.kind == ActionKind::Drive && a.phase == 0;
        return n;
    };
    home.params.hDrives = false;
    const Precomputation literal(home, tuesday());
    Planner literalPlanner(literal);
    const Plan oscillating = literalPlanner.plan(query({"p"}, hm(14, 0), hm(14, 30)));
    home.params.hDrives = true;
    const Precomputation project(home, tuesday());
    Planner projectPlanner(project);
    const Plan calm = projectPlanner.plan(query({"p"}, hm(14, 0), hm(14, 30)));
    qInfo("two rooms, 180 steps: %d drives with --h-drives off, %d with it on", entries(oscillating), entries(calm));
    QVERIFY(entries(oscillating) > oscillating.steps / 2);
    // Every entry beyond the last `cooldown` ones earns nothing, so at most cooldown + 1 drives.
    QVERIFY(entries(calm) <= home.params.cooldown + 1);
    checkTransitions(oscillating, literal.floor());
    checkTransitions(calm, project.floor());
}

void TestPlanner::barredRoomIsNeverEnteredWhileBarred()
{
    Home home = test::corridorHome(4, 8);
    const int quiet = home.regionIndex("p0a");
    const int never = home.regionIndex("p1a");
    // Both residents were just seen in their rooms.
    Query q = query({"r00", "r02"}, hm(13, 55), hm(14, 40), "c0");
    q.seen = {{"r00", "p0a", double(hm(13, 55))}, {"r02", "p1a", double(hm(13, 55))}};
    const auto entersWhileQuiet = [&](const Plan &plan) {
        return std::any_of(plan.actions.begin(), plan.actions.end(), [&](const PlannedAction &a) {
            return a.region == quiet && a.time >= hm(14, 0) && a.time < hm(14, 20);
        });
    };
    const auto entersNever = [&](const Plan &plan) {
        return std::any_of(plan.actions.begin(), plan.actions.end(),
                           [&](const PlannedAction &a) { return a.region == never; });
    };
    {
        // Without the restrictions the plan goes into both rooms (so the check below can fail).
        const Precomputation pre(home, tuesday());
        Planner planner(pre);
        const Plan free = planner.plan(q);
        QVERIFY(entersWhileQuiet(free));
        QVERIFY(entersNever(free));
    }
    home.regions[static_cast<size_t>(quiet)].robotQuiet = {{double(hm(14, 0)), double(hm(14, 20))}};
    home.regions[static_cast<size_t>(never)].robotAllowed = false;
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Plan plan = planner.plan(q);
    checkTransitions(plan, pre.floor());
    QVERIFY(!entersWhileQuiet(plan));
    QVERIFY(!entersNever(plan));
    // A warning for the resident whose room the robot may never enter.
    QVERIFY(std::any_of(plan.warnings.begin(), plan.warnings.end(), [](const Issue &i) { return i.feature == "r02"; }));
}

void TestPlanner::noPlanWhenEverythingIsBarred()
{
    Home home = test::rowHome({"common"});
    home.regions[0].robotQuiet = {{double(hm(13, 0)), double(hm(15, 0))}};
    home.residents.push_back(test::resident("p", "r0"));
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    try {
        planner.plan(query({"p"}, hm(14, 0), hm(14, 10)));
        QFAIL("expected InputError");
    } catch (const InputError &e) {
        QVERIFY(std::string(e.what()).rfind("no plan", 0) == 0);
    }
    // Leaving the quiet window: fine.
    QCOMPARE(planner.plan(query({"p"}, hm(15, 0), hm(15, 10))).steps, 60);
}

void TestPlanner::planFollowsTheTransitionSystem_data()
{
    QTest::addColumn<int>("residents");
    QTest::addColumn<int>("minutes");
    QTest::addColumn<int>("cooldown");
    QTest::addColumn<bool>("hDrives");
    QTest::newRow("K=15, 120 min") << 15 << 120 << 4 << true;
    QTest::newRow("K=5, 30 min, literal h") << 5 << 30 << 4 << false;
    QTest::newRow("K=10, 45 min, no h") << 10 << 45 << 0 << true;
    QTest::newRow("K=1, 7 s (one step)") << 1 << 0 << 4 << true;
}

void TestPlanner::planFollowsTheTransitionSystem()
{
    QFETCH(int, residents);
    QFETCH(int, minutes);
    QFETCH(int, cooldown);
    QFETCH(bool, hDrives);
    Home home = test::corridorHome(13, 25);
    home.params.cooldown = cooldown;
    home.params.hDrives = hDrives;
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Seconds deadline = minutes > 0 ? hm(13, 30 + minutes) : hm(13, 30, 7);
    const Plan plan = planner.plan(query(firstResidents(home, static_cast<size_t>(residents)), hm(13, 30), deadline));
    QCOMPARE(plan.steps, minutes > 0 ? minutes * 6 : 1);
    checkTransitions(plan, pre.floor());
    QVERIFY2(std::abs(plan.value - discountedSum(plan, home.params.gamma)) <= 1e-9 * std::abs(plan.value),
             qPrintable(QString("%1 vs %2").arg(plan.value, 0, 'g', 17).arg(discountedSum(plan, home.params.gamma), 0, 'g', 17)));
    QVERIFY(plan.value > 0);
}

void TestPlanner::deterministic()
{
    const Home home = test::corridorHome(13, 25);
    const Precomputation pre(home, tuesday());
    Planner a(pre);
    Planner b(pre);
    Query q = query(firstResidents(home, 15), hm(13, 30), hm(15, 30));
    q.seen = {{"r04", "b3", double(hm(13, 10))}};
    const Plan first = a.plan(q);
    a.plan(query({"r01"}, hm(9, 0), hm(9, 40))); // something else in between
    const Plan again = a.plan(q);
    const Plan other = b.plan(q);
    for (const Plan *p : {&again, &other}) {
        QCOMPARE(p->value, first.value);
        QCOMPARE(p->actions.size(), first.actions.size());
        for (size_t i = 0; i < first.actions.size(); ++i) {
            QCOMPARE(p->actions[i].kind, first.actions[i].kind);
            QCOMPARE(p->actions[i].region, first.actions[i].region);
            QCOMPARE(p->actions[i].reward, first.actions[i].reward);
        }
        QVERIFY(p->priority == first.priority);
        QVERIFY(p->regionLikelihood == first.regionLikelihood);
    }
}

void TestPlanner::waypointsVisitsAndPositions()
{
    const Home home = test::corridorHome(5, 10);
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Plan plan = planner.plan(query({"r03", "r08"}, hm(14, 0), hm(14, 30, 5), "c0"));
    const Floor &floor = pre.floor();
    QCOMPARE(plan.steps, 181); // ⌈1805/10⌉
    QCOMPARE(static_cast<int>(plan.waypoints.size()), plan.steps + 1);
    QVERIFY(std::abs(plan.waypoints.back().time - (hm(14, 0) + 1810)) < 1e-9);
    const double speed = home.params.robotSpeed;
    RegionIndex at = plan.from;
    for (int i = 0; i < plan.steps; ++i) {
        const PlannedAction &a = plan.actions[static_cast<size_t>(i)];
        const Point &w = plan.waypoints[static_cast<size_t>(i)].position;
        if (a.kind != ActionKind::Drive) {
            QVERIFY(dist(w, floor.rep(a.region)) < 1e-12);
            continue;
        }
        // Along the drive path at robot speed: arc length min(v·τ, len), τ = phase·Δt.
        const DrivePath &d = *floor.drive(at, a.to);
        QVERIFY(dist(w, along(d.path, std::min(speed * a.phase * plan.dt, d.length))) < 1e-9);
        if (a.phase + 1 == a.length)
            at = a.to;
    }
    // positionAt equals the waypoints at step boundaries and never leaves the floor in between.
    for (const Waypoint &w : plan.waypoints)
        QVERIFY(dist(plan.positionAt(w.time), w.position) < 1e-9);
    for (size_t i = 1; i < plan.track.size(); ++i)
        QVERIFY2(floor.insideFloor(plan.track[i - 1].position, plan.track[i].position),
                 qPrintable(QString("track segment %1 crosses a wall").arg(i)));
    QVERIFY(dist(plan.positionAt(hm(13, 0)), plan.waypoints.front().position) < 1e-12);
    // Visits: the start region at step 0, then one per change of region(α), arrivals in order.
    QCOMPARE(plan.visits.front().region, floor.indexOf("c0"));
    QCOMPARE(plan.visits.front().arrive, double(hm(14, 0)));
    size_t v = 0;
    for (const PlannedAction &a : plan.actions) {
        if (a.region != plan.visits[v].region) {
            ++v;
            QCOMPARE(plan.visits[v].region, a.region);
            QCOMPARE(plan.visits[v].arrive, a.time);
        }
        if (a.kind == ActionKind::Search) {
            QVERIFY(plan.visits[v].searchStart && *plan.visits[v].searchStart <= a.time);
            QVERIFY(plan.visits[v].searchEnd && *plan.visits[v].searchEnd >= a.time + plan.dt - 1e-9);
        }
    }
    QCOMPARE(v + 1, plan.visits.size());
}

void TestPlanner::queryErrors()
{
    Home home = test::corridorHome(3, 4);
    home.residents[1].absent = {{*Date::parse("2024-03-01"), *Date::parse("2024-03-10"), "holiday"}};
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const auto issues = [&](const Query &q) {
        try {
            planner.plan(q);
        } catch (const InputError &e) {
            return e.issues();
        }
        return Issues{};
    };
    QCOMPARE(issues(query({"r01"}, hm(14, 0), hm(14, 10))).size(), size_t(1));                // absent
    QCOMPARE(issues(query({"r01"}, hm(14, 0), hm(14, 10)))[0].feature, std::string("r01"));
    QCOMPARE(issues(query({"r99", "r00"}, hm(14, 0), hm(14, 10)))[0].feature, std::string("r99")); // unknown
    QCOMPARE(issues(query({"r00", "r00"}, hm(14, 0), hm(14, 10))).size(), size_t(1));          // twice
    QCOMPARE(issues(query({"r00"}, hm(14, 0), hm(14, 0))).size(), size_t(1));                 // deadline = start
    QCOMPARE(issues(query({"r00"}, hm(14, 0), hm(24, 0, 1))).size(), size_t(1));              // after 24:00
    QCOMPARE(issues(query({"r00"}, hm(14, 0), hm(14, 10), "attic"))[0].feature, std::string("attic"));
    QCOMPARE(issues(query({}, hm(14, 0), hm(14, 10))).size(), size_t(1));
    Query q = query({"r00"}, hm(14, 0), hm(14, 10));
    q.seen = {{"r00", "attic", 1.0}};
    QCOMPARE(issues(q).size(), size_t(1));
    // Several faults at once: one issue each.
    QCOMPARE(issues(query({"r99", "r01"}, hm(14, 0), hm(13, 0), "attic")).size(), size_t(4));
    QVERIFY(issues(query({"r00"}, hm(23, 50), hm(24, 0))).empty()); // up to 24:00 is fine
}

void TestPlanner::unreachableRoomWarns()
{
    Home home = test::corridorHome(3, 4);
    for (Doorway &d : home.doorways)
        if (d.between[1] == "p1a")
            d.closed = true; // residents pass, the robot does not
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Plan plan = planner.plan(query({"r00", "r02"}, hm(15, 0), hm(15, 10)));
    QCOMPARE(plan.warnings.size(), size_t(1));
    QCOMPARE(plan.warnings[0].feature, std::string("r02"));
    QVERIFY(plan.warnings[0].message.find("cannot be reached") != std::string::npos);
    QVERIFY(!plan.warnings[0].isError());
    // A resident busy for the whole window gets a warning too (r02 is busy 13:50–14:20).
    const Plan busy = planner.plan(query({"r02"}, hm(14, 0), hm(14, 10)));
    QCOMPARE(busy.warnings.size(), size_t(2));
    for (const PlannedAction &a : plan.actions)
        QVERIFY(a.region != pre.floor().indexOf("p1a"));
}

void TestPlanner::priorityAndAvailabilityShapes()
{
    const Home home = test::corridorHome(13, 25);
    const Precomputation pre(home, tuesday());
    Planner planner(pre);
    const Plan plan = planner.plan(query(firstResidents(home, 15), hm(13, 30), hm(15, 30)));
    QCOMPARE(plan.priority.rows(), 15);
    QCOMPARE(plan.priority.cols(), 720);
    QCOMPARE(plan.availability.rows(), 15);
    QCOMPARE(plan.regionLikelihood.rows(), 720);
    QCOMPARE(plan.regionLikelihood.cols(), pre.floor().regionCount());
    for (int i = 0; i < 720; ++i) {
        const double share = plan.priority.col(i).cwiseProduct(plan.availability.col(i)).sum();
        QVERIFY(plan.availability.col(i).sum() == 0 ? share == 0 : std::abs(share - 1) < 1e-9); // Eq. 15
    }
    QCOMPARE(plan.priorityAt(0, hm(13, 30)), plan.priority(0, 0));
    QCOMPARE(plan.priorityAt(3, hm(13, 30) + 15), plan.priority(3, 1));
    QCOMPARE(plan.priorityAt(0, hm(15, 30)), 0.0);
    QCOMPARE(plan.priorityAt(0, hm(13, 29)), 0.0);
}

// The plan's and the pre-computation's own clocks (what `musb bench` and the studio report): each
// is the time of its own work, inside the time measured around it. The speed itself is measured
// by tests/planner/bench (planner_bench) and `musb bench`, never asserted here.
void TestPlanner::planTimeIsMeasured()
{
    const Home home = test::corridorHome(4, 6);
    const auto before = std::chrono::steady_clock::now();
    const Precomputation pre(home, tuesday());
    const double outerPre = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
    QVERIFY(pre.milliseconds() > 0);
    QVERIFY(pre.milliseconds() <= outerPre + 1e-6);
    Planner planner(pre);
    Plan plan;
    for (int run = 0; run < 3; ++run) {
        const auto start = std::chrono::steady_clock::now();
        planner.plan(query(firstResidents(home, 4), hm(13, 30), hm(14, 30)), plan);
        const double outer = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        QVERIFY(plan.planMs > 0);
        QVERIFY(plan.planMs <= outer + 1e-6);
    }
}

QTEST_GUILESS_MAIN(TestPlanner)
#include "tst_planner.moc"
