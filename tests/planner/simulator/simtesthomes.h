#pragma once
// Small hand-made homes and helpers for the simulator and strategy tests (coordinates in metres).

#include "../floor/floortesthomes.h"

#include "model/floor.h"
#include "model/home.h"
#include "planning/planner.h"
#include "simulation/simulate.h"
#include "simulation/simulator.h"
#include "simulation/strategy.h"
#include "model/validation.h"

#include <QtGlobal>

#include <string>
#include <vector>

namespace musb::simtest {

// The floor tests' shapes: a rectangle, a region of a class; the planner tests' room classes.
using floortest::rectangle;
using floortest::region;
using test::standardClasses;

/// An open doorway between regions k and l, named after them ("door-k-l").
inline Doorway doorway(const std::string &k, const std::string &l, Point a, Point b)
{
    return test::door(k, l, a, b);
}

inline ScheduleItem item(double startH, double endH, std::string region, bool available)
{
    return test::item(startH * 3600, endH * 3600, std::move(region), available, "test");
}

/// The planner tests' resident, named by the id alone.
inline Resident resident(std::string id, std::string room, std::vector<ScheduleItem> schedule = {})
{
    Resident r = test::resident(std::move(id), std::move(room), std::move(schedule));
    r.name = r.id;
    return r;
}

/// Four 4 × 3 rooms around a ring: a (0–4 × 0–3, common) – b (4–8 × 0–3, corridor) – d (4–8 × 3–6,
/// private) – c (0–4 × 3–6, private); a and c share the wall y = 3 without a door.
/// Residents r1 in c, r2 in d; the robot starts in a.
inline Home ringHome()
{
    Home h;
    h.name = "ring";
    // r1 and r2 spend spare time in each other's rooms: the runs on this home were written with
    // the private rooms at 0.2.
    h.classes = standardClasses(0.2);
    h.regions = {region("a", "common", rectangle(0, 0, 4, 3)), region("b", "corridor", rectangle(4, 0, 8, 3)),
                 region("c", "private", rectangle(0, 3, 4, 6)), region("d", "private", rectangle(4, 3, 8, 6))};
    h.doorways = {doorway("a", "b", {4, 1}, {4, 2}), doorway("b", "d", {5, 3}, {6, 3}),
                  doorway("d", "c", {4, 4}, {4, 5})};
    h.residents = {resident("r1", "c"), resident("r2", "d")};
    h.robotStartRegion = "a";
    return h;
}

/// A thin room a (0–4 × 2–3, rep (2, 2.5)) under a small room c (1.2–2.8 × 3–3.9): every point of c
/// lies within 1.61 m of rep(a). With door, their whole shared edge is a doorway; else a wall.
inline Home wallHome(bool door)
{
    Home h;
    h.name = door ? "open" : "wall";
    h.classes = standardClasses();
    h.regions = {region("a", "common", rectangle(0, 2, 4, 3)), region("c", "private", rectangle(1.2, 3, 2.8, 3.9))};
    if (door)
        h.doorways = {doorway("a", "c", {1.2, 3}, {2.8, 3})};
    h.residents = {resident("r1", "c", {item(10, 16, "c", true)})};
    h.robotStartRegion = "a";
    return h;
}

/// A strategy that only rests: the robot stays where it starts.
class RestingStrategy final : public Strategy
{
public:
    std::string name() const override { return "rest"; }
    RobotCommand next(const RobotView &) override { return RobotCommand::rest(3600); }
};

inline Date testDate() { return Date{2024, 5, 6}; }
/// When the runs start, as the paper's: 13:30.
inline constexpr Seconds kAt = 13.5 * 3600;

/// A row e (6–10 × 2–3, the start) – p2 (4–6 × 2–3) – a (0–4 × 2–3) with c (1.2–2.8 × 3–3.9) behind
/// a doorway above a: r1 keeps an available appointment in c all afternoon, r2 an unavailable one
/// in p2, so she is seen on the way but never found and the run goes on.
inline Home findHome()
{
    Home h = wallHome(true);
    h.classes = standardClasses(0.2); // r1 and r2 may visit each other's rooms, c and p2, as in ringHome
    h.regions.push_back(region("p2", "private", rectangle(4, 2, 6, 3)));
    h.regions.push_back(region("e", "common", rectangle(6, 2, 10, 3)));
    h.doorways.push_back(doorway("a", "p2", {4, 2.2}, {4, 2.8}));
    h.doorways.push_back(doorway("p2", "e", {6, 2.2}, {6, 2.8}));
    h.residents.push_back(resident("r2", "p2", {item(10, 16, "p2", false)}));
    h.robotStartRegion = "e";
    return h;
}

/// Find these residents (by index) from start for `seconds`, the robot starting in region `from`.
inline SimQuery simQuery(const Precomputation &pre, std::vector<int> residents, Seconds start, Seconds seconds,
                         const std::string &from)
{
    SimQuery q;
    q.residents = std::move(residents);
    q.start = start;
    q.deadline = start + seconds;
    q.from = pre.floor().indexOf(from);
    return q;
}


/// Whether the home validates without errors; each error is printed, so a failing test says why.
inline bool valid(const Home &home)
{
    for (const Issue &issue : validate(home))
        if (issue.isError()) {
            qWarning("%s: %s", issue.feature.c_str(), issue.message.c_str());
            return false;
        }
    return true;
}

} // namespace musb::simtest
