// musb-belief (SPEC §13): negative information and its relaxation, the dwell after a sighting,
// no re-search within the cool-down where the belief is even, no look at a barred region,
// replanning after every search and detection, the Plan it outputs, and determinism.

#include "../simulator/simtesthomes.h"

#include "planning/beliefplanner.h"
#include "simulation/beliefstrategy.h"
#include "simulation/experiment.h"
#include "model/floor.h"
#include "model/geometry.h"
#include "planning/planner.h"
#include "planning/searchplanner.h"
#include "simulation/simworld.h"
#include "model/validation.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::simtest;

namespace {

/// A corridor h (0–24 × 0–2, the robot's start) with six equal private rooms p1…p6 above it
/// (4 × 4 each, a door each) and, behind x (a corridor the robot may never enter, east of h), b1,
/// r1's own room. r1 has no schedule, so her prior is the same in every p.
Home combOfSixEqualRooms()
{
    Home h;
    h.name = "comb";
    h.classes = {{"corridor", "Corridor", 0.5, false, ""}, {"private", "Private room", 0.5, true, ""}};
    h.regions.push_back(region("h", "corridor", rectangle(0, 0, 24, 2)));
    for (int i = 0; i < 6; ++i) {
        const std::string id = "p" + std::to_string(i + 1);
        h.regions.push_back(region(id, "private", rectangle(4 * i, 2, 4 * i + 4, 6)));
        h.doorways.push_back(doorway("h", id, {4.0 * i + 1.5, 2}, {4.0 * i + 2.5, 2}));
    }
    h.regions.push_back(region("x", "corridor", rectangle(24, 0, 30, 2)));
    h.regions.back().robotAllowed = false;
    h.regions.push_back(region("b1", "private", rectangle(30, 0, 34, 3)));
    h.doorways.push_back(doorway("h", "x", {24, 0.5}, {24, 1.5}));
    h.doorways.push_back(doorway("x", "b1", {30, 0.5}, {30, 1.5}));
    h.residents = {resident("r1", "b1")};
    h.robotStartRegion = "h";
    return h;
}

std::vector<RegionIndex> searchesOf(const BeliefPlan &plan)
{
    std::vector<RegionIndex> out;
    for (const BeliefStep &s : plan.steps)
        if (s.kind == BeliefStep::Kind::Search)
            out.push_back(s.region);
    return out;
}

/// r1 wanted from kAt for `minutes`, the robot starting in h.
Query queryForR1(Seconds minutes)
{
    Query query;
    query.find = {"r1"};
    query.start = kAt;
    query.deadline = kAt + minutes * 60;
    query.from = "h";
    return query;
}

/// combOfSixEqualRooms where r1's day has one appointment, in p6 from `from` to `to`, not to be
/// disturbed.
Home combOfSixEqualRoomsWithAppointment(Seconds from, Seconds to)
{
    Home home = combOfSixEqualRooms();
    home.residents[0].schedule = {item(from / 3600.0, to / 3600.0, "p6", false)};
    return home;
}

/// musb-belief looking for r1 from kAt for 30 minutes on the simulated robot, r1 keeping every
/// appointment: the runs with seeds 1 … seeds (the world and the planners made once, as the
/// experiment makes them).
std::vector<SimulationResult> findR1(const Precomputation &pre, std::uint64_t seeds)
{
    const SimWorld world(pre);
    Planner musb(pre);
    BeliefPlanner belief(pre);
    const SimQuery q = simQuery(pre, {pre.home().residentIndex("r1")}, kAt, 1800, "h");
    SimulationOptions options = SimulationOptions::forHome(pre.home());
    options.residents.pMiss = 0;
    std::vector<SimulationResult> results;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        BeliefStrategy strategy(world, belief, strategyContext(world, musb, q, seed, &belief));
        Simulator simulator(world, q, options, seed);
        results.push_back(simulator.run(strategy));
    }
    return results;
}

} // namespace

class TestBelief : public QObject
{
    Q_OBJECT

private slots:
    void negativeInformationAndRelaxation();
    void dwellKeepsTheMass();
    void theHomeSetsDetectionAndDwell();
    void scheduleEndsTheDwell();
    void noResearchWithinTheCooldown();
    void neverLooksAtABarredRegion();
    void planIsAPlan();
    void wholeWindowPlanRestsOnceFound();
    void planSearchesWhenThePlannerMeantIt();
    void waitsOutsideTheDoorForAnAppointmentsEnd();
    void looksElsewhereForAnAppointmentSheMaySkip();
    void aLookBeforeHerAppointmentDoesNotHideHerArrival();
    void meetsHerAsSheArrivesForAnAppointment();
    void rolloutsCountTheTalkWithAFoundResident();
    void replanKnowsWhatTheRobotCarriedOut();
    void replansAfterEverySearchAndDetection();
    void deterministicPerSeed();
};

void TestBelief::negativeInformationAndRelaxation()
{
    const Home home = combOfSixEqualRooms();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    const int r1 = home.residentIndex("r1");
    const RegionIndex p3 = pre.floor().indexOf("p3");
    const Real q = planner.detectProbability();
    const Seconds tau = Parameters().dwellMinutes * 60;
    QCOMPARE(q, 0.9);

    LookMemory looks = planner.noLooks();
    const Vector before = planner.belief(r1, kAt, {}, looks);
    QCOMPARE(before.sum(), 1.0);
    looks.look(p3, kAt, q, LookMemory::Look::Sweep);
    for (const Seconds later : {0.0, tau, 3 * tau}) {
        // b(R) = L(R)·(1 − q·e^(−Δ/τ)) / (1 − L(R)·q·e^(−Δ/τ)): lowered, renormalised, relaxing.
        const Vector prior = planner.belief(r1, kAt + later, {}, planner.noLooks());
        const Vector after = planner.belief(r1, kAt + later, {}, looks);
        const Real kept = 1 - q * std::exp(-later / tau);
        const Real expected = prior[p3] * kept / (1 - prior[p3] * (1 - kept));
        QVERIFY2(std::abs(after[p3] - expected) < 1e-12, qPrintable(QString::number(later)));
        QVERIFY(std::abs(after.sum() - 1) < 1e-9);
        QVERIFY(after[p3] < prior[p3]);
        const RegionIndex p4 = pre.floor().indexOf("p4");
        QVERIFY(after[p4] > prior[p4]); // the mass went elsewhere
    }
    // A pass sees only part of a room: it lowers it by less than a search.
    LookMemory passed = planner.noLooks();
    planner.recordPasses({pre.floor().indexOf("h"), p3}, kAt, passed);
    const Vector afterPass = planner.belief(r1, kAt, {}, passed);
    QVERIFY(afterPass[p3] < before[p3]);
    QVERIFY(afterPass[p3] > planner.belief(r1, kAt, {}, looks)[p3]);
    // Passes are independent: a second one lowers the room again, by (1 − s) of what is left.
    const Real s = 1 - passed.factor(p3, kAt);
    QVERIFY(s > 0 && s < q);
    QCOMPARE(passed.fresh(p3, kAt, s, LookMemory::Look::Pass), s);
    planner.recordPasses({pre.floor().indexOf("h"), p3}, kAt, passed);
    QVERIFY(std::abs(passed.factor(p3, kAt) - (1 - s) * (1 - s)) < 1e-12);
    // A sweep misses what the sweeps before it missed: right after one it finds nothing, and the
    // belief stays; later it finds what came back since, which leaves the room at 1 − q again.
    QCOMPARE(looks.fresh(p3, kAt, q, LookMemory::Look::Sweep), 0.0);
    looks.look(p3, kAt, q, LookMemory::Look::Sweep);
    QVERIFY(std::abs(looks.factor(p3, kAt) - (1 - q)) < 1e-12);
    const Real back = q * (1 - std::exp(-tau / tau)) / (1 - q * std::exp(-tau / tau));
    QVERIFY(std::abs(looks.fresh(p3, kAt + tau, q, LookMemory::Look::Sweep) - back) < 1e-12);
    looks.look(p3, kAt + tau, q, LookMemory::Look::Sweep);
    QVERIFY(std::abs(looks.factor(p3, kAt + tau) - (1 - q)) < 1e-12);
    // A sweep after a pass covers the pass's ground too: the room is at 1 − q, not lower.
    LookMemory passThenSearch = planner.noLooks();
    planner.recordPasses({pre.floor().indexOf("h"), p3}, kAt - 10, passThenSearch);
    planner.recordSearch(p3, kAt - 10, 10, kAt, passThenSearch);
    QVERIFY(std::abs(passThenSearch.factor(p3, kAt) - (1 - q)) < 1e-12);
}

void TestBelief::dwellKeepsTheMass()
{
    // Seen in p3 a moment ago: L spreads her over every room she could have walked to, the dwell
    // keeps most of her where she was seen.
    const Home home = combOfSixEqualRooms();
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    const int r1 = home.residentIndex("r1");
    const RegionIndex p3 = pre.floor().indexOf("p3");
    const std::vector<Detection> seen{{"r1", "p3", kAt - 20}};
    const Seconds tau = Parameters().dwellMinutes * 60;
    for (const Seconds later : {60.0, 120.0, 300.0, tau}) {
        const Vector b = planner.belief(r1, kAt + later, seen, planner.noLooks());
        QVERIFY2(b[p3] >= std::exp(-(later + 20) / tau) - 1e-12, qPrintable(QString::number(later)));
        QVERIFY(std::abs(b.sum() - 1) < 1e-9);
    }
    QVERIFY(planner.belief(r1, kAt + 120, seen, planner.noLooks())[p3] > 0.75); // e^(−140/600) = 0.79
    // A search there in vain since the sighting takes the dwell down with it.
    LookMemory looks = planner.noLooks();
    looks.look(p3, kAt + 60, planner.detectProbability(), LookMemory::Look::Sweep);
    QVERIFY(planner.belief(r1, kAt + 60, seen, looks)[p3] < 0.2);
}

void TestBelief::theHomeSetsDetectionAndDwell()
{
    // search_detect_prob and dwell_minutes of the home's parameters are q and τ (SPEC §13).
    Home home = combOfSixEqualRooms();
    home.params.searchDetectProb = 0.6;
    home.params.dwellMinutes = 25;
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    QCOMPARE(planner.detectProbability(), 0.6);
    QCOMPARE(planner.noLooks().tau(), 25 * 60.0);
    const int r1 = home.residentIndex("r1");
    const RegionIndex p3 = pre.floor().indexOf("p3");
    // The longer dwell holds a sighting longer than the default's e^(−Δ/600) would.
    const std::vector<Detection> seen{{"r1", "p3", kAt}};
    const Seconds later = 900;
    const Real held = planner.belief(r1, kAt + later, seen, planner.noLooks())[p3];
    QVERIFY(held >= std::exp(-later / (25 * 60.0)) - 1e-12);
    QVERIFY(held > std::exp(-later / (Parameters().dwellMinutes * 60)) + 0.1);
}

void TestBelief::scheduleEndsTheDwell()
{
    Home home = combOfSixEqualRooms();
    home.residents[0].schedule = {item(13.6, 16, "p6", true)}; // 13:36
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    const int r1 = home.residentIndex("r1");
    const RegionIndex p3 = pre.floor().indexOf("p3");
    const std::vector<Detection> seen{{"r1", "p3", kAt}};
    QVERIFY(planner.belief(r1, kAt + 120, seen, planner.noLooks())[p3] > 0.8);
    const Seconds after = 13.6 * 3600 + 60;
    const Vector b = planner.belief(r1, after, seen, planner.noLooks());
    QVERIFY2(b[p3] < std::exp(-(after - kAt) / 600), qPrintable(QString::number(b[p3])));
    QVERIFY(b[pre.floor().indexOf("p6")] > b[p3]);
}

void TestBelief::noResearchWithinTheCooldown()
{
    // Where the belief is even (six equal rooms), the plan searches every one of them before it
    // comes back to any (its own searches are its negative information); after that, a room comes
    // back within the cool-down only where its belief has relaxed above the others'.
    const Home home = combOfSixEqualRooms();
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    const BeliefPlan plan = planner.plan({home.residentIndex("r1")}, kAt, kAt + 900, pre.floor().indexOf("h"), {},
                                         planner.noLooks());
    const std::vector<RegionIndex> searched = searchesOf(plan);
    QVERIFY2(searched.size() >= 8, qPrintable(QString::number(searched.size())));
    const int cooldown = home.params.cooldown;
    std::vector<bool> once(static_cast<size_t>(pre.floor().regionCount()), false);
    const auto allRoomsOnce = [&] {
        for (int i = 1; i <= 6; ++i)
            if (!once[static_cast<size_t>(pre.floor().indexOf("p" + std::to_string(i)))])
                return false;
        return true;
    };
    for (size_t j = 0; j < searched.size(); ++j) {
        for (size_t i = j >= static_cast<size_t>(cooldown) ? j - cooldown : 0; i < j; ++i)
            QVERIFY2(searched[i] != searched[j] || allRoomsOnce(),
                     qPrintable(QStringLiteral("%1 searched again after %2 searches, before every room was")
                                    .arg(QString::fromStdString(pre.floor().regionId(searched[j])))
                                    .arg(j - i)));
        once[static_cast<size_t>(searched[j])] = true;
    }
    QVERIFY(allRoomsOnce());
    for (RegionIndex r : searched)
        QVERIFY(pre.floor().regionId(r) != "x" && pre.floor().regionId(r) != "b1");
}

void TestBelief::neverLooksAtABarredRegion()
{
    Home home = combOfSixEqualRooms();
    home.regions[3].robotQuiet = {{13 * 3600, 15 * 3600}}; // p3, all the window
    home.regions[4].robotQuiet = {{13.6 * 3600, 13.8 * 3600}}; // p4, a while
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    const Query query = queryForR1(30);
    const Plan plan = planner.plan(query);
    for (const PlannedAction &a : plan.actions)
        if (a.kind == ActionKind::Search || a.region == pre.floor().indexOf("p3"))
            QVERIFY2(pre.floor().robotAllowedAt(a.region, a.time),
                     qPrintable(QStringLiteral("step %1 in %2").arg(a.step).arg(QString::fromStdString(pre.floor().regionId(a.region)))));
}

void TestBelief::planIsAPlan()
{
    const Home home = findHome();
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    QCOMPARE(planner.kind(), PlannerId::MusbBelief);
    Query query;
    query.find = {"r1", "r2"};
    query.start = kAt;
    query.deadline = kAt + 600;
    query.from = "e";
    query.seen = {{"r2", "p2", kAt - 30}};
    const Plan plan = planner.plan(query);
    QCOMPARE(plan.steps, 60);
    QCOMPARE(int(plan.actions.size()), plan.steps);
    QCOMPARE(int(plan.waypoints.size()), plan.steps + 1);
    Real value = 0;
    Real discount = 1;
    bool searchesC = false;
    for (size_t i = 0; i < plan.actions.size(); ++i) {
        const PlannedAction &a = plan.actions[i];
        QCOMPARE(a.step, int(i));
        QVERIFY(a.phase >= 0 && a.phase < a.length);
        if (i > 0 && a.phase > 0) { // a sequence goes on with the same kind and length
            QCOMPARE(int(plan.actions[i - 1].kind), int(a.kind));
            QCOMPARE(plan.actions[i - 1].length, a.length);
            QCOMPARE(plan.actions[i - 1].phase, a.phase - 1);
        }
        if (a.kind == ActionKind::Drive)
            QVERIFY(pre.floor().drive(i >= size_t(a.phase) + 1 ? plan.actions[i - a.phase - 1].region : plan.from, a.to));
        searchesC = searchesC || (a.kind == ActionKind::Search && pre.floor().regionId(a.region) == "c");
        value += discount * a.reward;
        discount *= home.params.gamma;
    }
    QVERIFY(std::abs(value - plan.value) < 1e-9);
    QVERIFY2(searchesC, "the plan never looks where r1 has her appointment");
    QCOMPARE(plan.priority.rows(), 2);
    QCOMPARE(plan.regionLikelihood.rows(), plan.steps);
    QVERIFY(!plan.visits.empty());
}

void TestBelief::wholeWindowPlanRestsOnceFound()
{
    // Two hours for one resident on a small floor: the Plan searches until she is 90 % likely
    // found under the belief, then rests; without that end it would search the whole window.
    const Home home = combOfSixEqualRooms();
    const Precomputation pre(home, testDate());
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    const Query query = queryForR1(120);
    const Plan plan = planner.plan(query);
    const auto lastSearch = std::find_if(plan.actions.rbegin(), plan.actions.rend(),
                                         [](const PlannedAction &a) { return a.kind == ActionKind::Search; });
    QVERIFY(lastSearch != plan.actions.rend());
    const auto tail = static_cast<int>(std::distance(plan.actions.rbegin(), lastSearch));
    QVERIFY2(tail > plan.steps / 2, qPrintable(QStringLiteral("%1 of %2 steps rest at the end").arg(tail).arg(plan.steps)));
    QCOMPARE(plan.actions.back().kind, ActionKind::Rest);
}

void TestBelief::planSearchesWhenThePlannerMeantIt()
{
    // The whole-window Plan runs in whole steps of Δt (a hop, a search: a whole number of them
    // each), and the robot link holds its clock. The planner times it the same way, so that each
    // of the Plan's searches begins when the planner meant it to — timed in free seconds, the Plan
    // fell behind by a step every hop or two, and searched rooms after the appointment that made
    // them worthless (or not to be entered) had begun. r1 naps in p6 from 13:40.
    const Home home = combOfSixEqualRoomsWithAppointment(kAt + 600, kAt + 3600);
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    BeliefPlanner belief(pre);
    const Query query = queryForR1(30);
    Plan plan;
    belief.plan(query, plan);
    const BeliefPlan macro = belief.plan({home.residentIndex("r1")}, query.start, query.deadline,
                                         pre.floor().indexOf("h"), {}, belief.noLooks(), true);
    std::vector<const PlannedAction *> runs; // the Plan's searches, each at its first step
    for (const PlannedAction &a : plan.actions)
        if (a.kind == ActionKind::Search && a.phase == 0)
            runs.push_back(&a);
    QVERIFY2(runs.size() >= 4, qPrintable(QString::number(runs.size())));
    size_t k = 0;
    for (const BeliefStep &step : macro.steps) {
        if (step.kind != BeliefStep::Kind::Search || k == runs.size())
            continue;
        QCOMPARE(runs[k]->region, step.region);
        QVERIFY2(std::abs(runs[k]->time - step.arrive) < 1e-6,
                 qPrintable(QStringLiteral("search %1 of %2: the Plan's at %3 s, the planner's at %4 s")
                                .arg(k + 1).arg(pre.floor().regionId(step.region).c_str())
                                .arg(runs[k]->time - kAt).arg(step.arrive - kAt)));
        ++k;
    }
    QCOMPARE(k, runs.size());
    const RegionIndex p6 = pre.floor().indexOf("p6");
    for (const PlannedAction *a : runs)
        QVERIFY2(a->region != p6 || a->time + a->length * plan.dt <= kAt + 600,
                 qPrintable(QString::number(a->time - kAt)));
}

void TestBelief::waitsOutsideTheDoorForAnAppointmentsEnd()
{
    // r1 is at the hairdresser's in p6 until 13:40, not to be disturbed, and free after: the plan
    // waits in the corridor, enters p6 as she becomes available and meets her as she leaves.
    const Seconds ends = 13 * 3600 + 40 * 60;
    const Home home = combOfSixEqualRoomsWithAppointment(13 * 3600, ends);
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const RegionIndex h = pre.floor().indexOf("h"), p6 = pre.floor().indexOf("p6");
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    const Query query = queryForR1(30);
    const Plan plan = planner.plan(query);
    const auto firstSearch = std::find_if(plan.actions.begin(), plan.actions.end(), [&](const PlannedAction &a) {
        return a.kind == ActionKind::Search && a.region == p6;
    });
    QVERIFY(firstSearch != plan.actions.end());
    QVERIFY2(std::abs(firstSearch->time - ends) <= 2 * plan.dt, qPrintable(QString::number(firstSearch->time - ends)));
    QVERIFY(std::any_of(plan.actions.begin(), firstSearch, [&](const PlannedAction &a) {
        return a.kind == ActionKind::Rest && a.region == h && a.time > ends - 300;
    }));
    for (auto a = plan.actions.begin(); a != firstSearch; ++a)
        QVERIFY2(a->region != p6 || a->time >= ends - 2 * plan.dt, qPrintable(QString::number(a->time - ends)));

    // Executed: never in p6 before her appointment ends, and she is met soon after it, for every
    // seed where she kept it.
    const std::vector<SimulationResult> runs = findR1(pre, 5);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const SimulationResult &result = runs[seed - 1];
        for (const SimAction &a : result.actions)
            QVERIFY2(a.end > ends - 60 || (a.region != p6 && a.to != p6),
                     qPrintable(QStringLiteral("seed %1: in p6 at %2 s before the end").arg(seed).arg(ends - a.start)));
        QCOMPARE(result.found.size(), size_t(1));
        QVERIFY2(result.found[0].time <= ends + 120, qPrintable(QString::number(result.found[0].time - ends)));
    }
}

void TestBelief::looksElsewhereForAnAppointmentSheMaySkip()
{
    // r1 has physiotherapy in p6 all through the window, not to be disturbed. She keeps such an
    // appointment with p_a; with 1 − p_a she skips it and is free wherever her spare time takes
    // her. So the plan searches for her, never in p6, and only because she may skip it.
    Home home = combOfSixEqualRoomsWithAppointment(13 * 3600, 15 * 3600);
    QVERIFY(valid(home));
    const auto searches = [](const Home &h) {
        const Precomputation pre(h, testDate());
        SearchPlanner planner(pre, PlannerId::MusbBelief);
        const Plan plan = planner.plan(queryForR1(30));
        std::vector<RegionIndex> out;
        for (const PlannedAction &a : plan.actions) {
            if (a.kind == ActionKind::Search && (out.empty() || out.back() != a.region))
                out.push_back(a.region);
            if (a.region == pre.floor().indexOf("p6"))
                out.push_back(-1); // marks a step in p6
        }
        return out;
    };
    const std::vector<RegionIndex> mayskip = searches(home);
    QVERIFY(!mayskip.empty());
    QVERIFY2(std::find(mayskip.begin(), mayskip.end(), -1) == mayskip.end(), "the plan enters p6 during her appointment");
    home.params.pA = 1; // she never skips: there is no one to look for until 15:00
    QVERIFY(searches(home).empty());
}

void TestBelief::aLookBeforeHerAppointmentDoesNotHideHerArrival()
{
    // r1's nap in p6 begins at 13:40. A search of p6 at 13:30 finds her not there; by 13:39:30 the
    // schedule has brought her there (L concentrates on p6), and that look says nothing of it: it
    // lowers only the mass she had in p6 when it was made.
    const Seconds begins = 13 * 3600 + 40 * 60;
    const Home home = combOfSixEqualRoomsWithAppointment(begins, 15 * 3600);
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    const int r1 = home.residentIndex("r1");
    const RegionIndex p6 = pre.floor().indexOf("p6");
    const Real q = planner.detectProbability();
    LookMemory looks = planner.noLooks();
    looks.look(p6, kAt, q, LookMemory::Look::Sweep);

    const Vector thenPrior = planner.belief(r1, kAt, {}, planner.noLooks());
    const Vector thenAfter = planner.belief(r1, kAt, {}, looks);
    QVERIFY(std::abs(thenAfter[p6] - thenPrior[p6] * (1 - q) / (1 - thenPrior[p6] * q)) < 1e-12);

    const Seconds arriving = begins - 30;
    const Vector prior = planner.belief(r1, arriving, {}, planner.noLooks());
    const Vector after = planner.belief(r1, arriving, {}, looks);
    QVERIFY2(prior[p6] > 2 * thenPrior[p6], qPrintable(QString::number(prior[p6])));
    // L(p6) − what the look removed of the mass there at 13:30, renormalised.
    const Real removed = thenPrior[p6] * q * std::exp(-(arriving - kAt) / (home.params.dwellMinutes * 60));
    const Real expected = (prior[p6] - removed) / (1 - removed);
    QVERIFY2(std::abs(after[p6] - expected) < 1e-9,
             qPrintable(QStringLiteral("%1 against %2").arg(after[p6]).arg(expected)));
    QVERIFY(after[p6] > 0.8 * prior[p6]);
}

void TestBelief::meetsHerAsSheArrivesForAnAppointment()
{
    // r1's physiotherapy in p6 begins at 13:36, not to be disturbed, until 14:30. Residents come a
    // minute early: the plan is in p6 just before it begins and meets her there, for every seed.
    const Seconds begins = 13 * 3600 + 36 * 60;
    const Home home = combOfSixEqualRoomsWithAppointment(begins, 14.5 * 3600);
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const RegionIndex p6 = pre.floor().indexOf("p6");
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    const Plan plan = planner.plan(queryForR1(30));
    QVERIFY(std::any_of(plan.actions.begin(), plan.actions.end(), [&](const PlannedAction &a) {
        return a.kind == ActionKind::Search && a.region == p6 && a.time >= begins - 90 && a.time < begins;
    }));
    for (const PlannedAction &a : plan.actions)
        QVERIFY2(a.kind != ActionKind::Search || a.region != p6 || a.time < begins,
                 qPrintable(QStringLiteral("a search of p6 %1 s into her appointment").arg(a.time - begins)));
    // The plan means it: a wait (outside her door) that enters p6 to be done as it begins.
    BeliefPlanner belief(pre);
    const BeliefPlan macro = belief.plan({home.residentIndex("r1")}, kAt, kAt + 1800, pre.floor().indexOf("h"), {},
                                         belief.noLooks(), true);
    QVERIFY(std::any_of(macro.steps.begin(), macro.steps.end(), [&](const BeliefStep &s) {
        return s.kind == BeliefStep::Kind::Search && s.region == p6 && s.waits && s.end <= begins + 1e-9
            && s.end > begins - 60;
    }));

    const std::vector<SimulationResult> runs = findR1(pre, 8);
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const SimulationResult &result = runs[seed - 1];
        QVERIFY2(result.found.size() == 1 && result.found[0].time < begins,
                 qPrintable(QStringLiteral("seed %1: not found before her appointment").arg(seed)));
    }
}

void TestBelief::rolloutsCountTheTalkWithAFoundResident()
{
    // SPEC §7: the robot stops a minute with a resident it finds. The rollouts count it in
    // expectation: a step begins after the one before ended by up to a minute, by that step's
    // chance of a find. The whole-window Plan runs its steps back to back (a find ends it).
    const Home home = combOfSixEqualRooms();
    const Precomputation pre(home, testDate());
    BeliefPlanner planner(pre);
    for (const bool wholeWindow : {false, true}) {
        const BeliefPlan plan = planner.plan({home.residentIndex("r1")}, kAt, kAt + 900, pre.floor().indexOf("h"),
                                             {}, planner.noLooks(), wholeWindow);
        QVERIFY(plan.steps.size() >= 3);
        Seconds talked = 0;
        for (size_t k = 1; k < plan.steps.size(); ++k) {
            const Seconds gap = plan.steps[k].start - plan.steps[k - 1].end;
            QVERIFY2(gap > -1e-9 && gap < 60 + 1e-9, qPrintable(QString::number(gap)));
            talked += gap;
        }
        if (wholeWindow)
            QCOMPARE(talked, 0.0);
        else // r1 is found with some chance on every search: several seconds of talk in all
            QVERIFY2(talked > 5, qPrintable(QString::number(talked)));
    }
}

void TestBelief::replanKnowsWhatTheRobotCarriedOut()
{
    // The robot link's replans (SPEC §11): what the robot did of the last plan — its passes and
    // its searches, one cut short counting its share — is negative information for the next, so
    // a replan does not send it back into the rooms it has just searched in vain.
    const Home home = combOfSixEqualRooms();
    const Precomputation pre(home, testDate());
    SearchPlanner planner(pre, PlannerId::MusbBelief);
    const Plan first = planner.plan(queryForR1(30));
    std::vector<const Visit *> searches;
    for (const Visit &v : first.visits)
        if (v.searchStart)
            searches.push_back(&v);
    QVERIFY(searches.size() >= 3);
    const Seconds until = *searches[1]->searchEnd; // two rooms searched, the robot in the second
    LookMemory looks = planner.noLooks();
    planner.recordPlan(first, until, looks);
    for (const Visit *v : {searches[0], searches[1]})
        QVERIFY2(looks.factor(v->region, until) < 0.2, pre.floor().regionId(v->region).c_str());
    QVERIFY(looks.factor(pre.floor().indexOf("h"), until) < 1); // the corridor, passed
    QCOMPARE(looks.factor(searches[2]->region, until), 1.0);     // not yet searched

    Query again = queryForR1(30);
    again.start = until;
    again.from = pre.floor().regionId(searches[1]->region);
    const auto nextSearches = [&](const LookMemory *known) {
        std::vector<RegionIndex> out;
        for (const Visit &v : planner.plan(again, known).visits)
            if (v.searchStart && out.size() < 4 && (out.empty() || out.back() != v.region))
                out.push_back(v.region);
        return out;
    };
    const auto revisits = [&](const std::vector<RegionIndex> &next) {
        return std::count_if(next.begin(), next.end(), [&](RegionIndex r) {
            return r == searches[0]->region || r == searches[1]->region;
        });
    };
    // The four rooms not searched yet come first; without its looks the plan would go back.
    const std::vector<RegionIndex> knowing = nextSearches(&looks);
    QCOMPARE(knowing.size(), size_t(4));
    QCOMPARE(revisits(knowing), 0L);
    QVERIFY(revisits(nextSearches(nullptr)) > 0);

    // A search cut short at half its length counts half, and only the search: the drive into
    // the room (the second search's; the first is of the start region) stopped at its door, so
    // its arrival leg is no look of its own.
    const Visit &entered = *searches[1];
    QVERIFY(&entered != &first.visits.front());
    const Seconds cutAt = (*entered.searchStart + *entered.searchEnd) / 2;
    LookMemory half = planner.noLooks();
    planner.recordPlan(first, cutAt, half);
    const Real cut = 1 - half.factor(entered.region, cutAt);
    QVERIFY2(std::abs(cut - home.params.searchDetectProb / 2) < 1e-9, qPrintable(QString::number(cut)));
}

void TestBelief::replansAfterEverySearchAndDetection()
{
    // r2 spends her spare time anywhere; r3 is seen in p2, unavailable, and never found.
    Home home = combOfSixEqualRooms();
    home.residents.push_back(resident("r2", "p4"));
    home.residents.push_back(resident("r3", "p2", {item(13, 16, "p2", false)}));
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    const SimWorld world(pre);
    Planner planner(pre);
    const SimQuery q = simQuery(pre, {home.residentIndex("r2"), home.residentIndex("r3")}, kAt, 1200, "h");
    BeliefPlanner belief(pre);
    const StrategyContext context = strategyContext(world, planner, q, 0, &belief);
    BeliefStrategy strategy(world, belief, context);
    SimulationOptions options = SimulationOptions::forHome(home);
    options.residents.pMiss = 0;
    Simulator simulator(world, q, options, 9);
    const SimulationResult result = simulator.run(strategy);

    const std::vector<Seconds> &plans = strategy.planTimes();
    QCOMPARE(plans.front(), kAt);
    QCOMPARE(result.plans, int(plans.size()));
    QCOMPARE(int(result.planDurationsMs.size()), result.plans);
    const auto plannedAt = [&](Seconds t) {
        return std::any_of(plans.begin(), plans.end(), [&](Seconds p) { return std::abs(p - t) < 1e-6; });
    };
    int searches = 0;
    int timed = 0;
    for (size_t i = 0; i < result.actions.size(); ++i) {
        const SimAction &a = result.actions[i];
        if (a.kind != SimAction::Kind::Search || a.end >= result.end - 1e-6)
            continue;
        ++searches;
        QVERIFY2(plannedAt(a.end), qPrintable(QStringLiteral("no plan after the search ending at %1").arg(a.end - kAt)));
        // A search right after the drive in (which stops at the door) is the room's sweep from
        // there: as long as the planner times it, and shorter than the random walk's A · 1 s/m².
        QVERIFY(belief.searchTime(a.region) < pre.floor().area(a.region) * home.params.searchSecondsPerM2);
        const SimAction *before = i > 0 ? &result.actions[i - 1] : nullptr;
        if (a.completed && before && before->kind == SimAction::Kind::Drive && before->to == a.region && before->completed) {
            ++timed;
            // The strategy's record of it: begun at the door it came in by, timed by its sweep.
            const auto &begun = strategy.searches();
            const auto search = std::find_if(begun.begin(), begun.end(),
                                             [&](const BeliefStrategy::Search &s) { return std::abs(s.start - a.start) < 1e-6; });
            QVERIFY(search != begun.end());
            QCOMPARE(search->region, a.region);
            const DrivePath *drive = pre.floor().drive(before->region, a.region);
            QVERIFY(drive);
            QVERIFY(musb::distance(search->from, drive->door()) <= home.params.robotSpeed * home.params.dt + 1e-9);
            QCOMPARE(search->seconds, belief.sweepTime(a.region, search->from));
            QVERIFY2(std::abs(a.end - a.start - search->seconds) < 1e-6,
                     qPrintable(QStringLiteral("a search of %1 s, planned as %2 s").arg(a.end - a.start).arg(search->seconds)));
        }
    }
    QVERIFY(timed >= 1);
    QVERIFY(searches >= 1);
    for (const SimFound &f : result.found) {
        // After a find: a plan once the minute's talk is over (and a drive under way is done).
        const auto next = std::upper_bound(plans.begin(), plans.end(), f.time);
        QVERIFY(next != plans.end());
        QVERIFY(*next >= f.time + 60 - 1e-6 && *next <= f.time + 60 + 20);
    }
    QVERIFY(std::none_of(result.found.begin(), result.found.end(),
                         [&](const SimFound &f) { return f.resident == home.residentIndex("r3"); }));
}

void TestBelief::deterministicPerSeed()
{
    // Same seed, same runs — whatever the number of threads.
    Home home = combOfSixEqualRooms();
    home.residents.push_back(resident("r2", "p4", {item(13, 16, "p5", true)}));
    home.residents.push_back(resident("r3", "p2", {item(13, 14, "p6", false)}));
    QVERIFY(valid(home));
    const Precomputation pre(home, testDate());
    ExperimentOptions options;
    options.strategies = {"musb-belief", "oracle"};
    options.ns = {2};
    options.deadlinesMin = {10, 20};
    options.runs = 3;
    options.seed = 4;
    options.threads = 1;
    const ExperimentResult one = Experiment(pre, options).run();
    options.threads = 2;
    const ExperimentResult two = Experiment(pre, options).run();
    QCOMPARE(QString::fromStdString(one.csv()), QString::fromStdString(two.csv()));
    QCOMPARE(one.timing.size(), size_t(2));
    QVERIFY(one.timing[0].plans > 0);
    QVERIFY(one.timing[0].p95Ms >= 0);
    QCOMPARE(one.timing[1].plans, 0); // the oracle does not plan
}

QTEST_GUILESS_MAIN(TestBelief)
#include "tst_belief.moc"
