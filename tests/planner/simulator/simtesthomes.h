#pragma once
// Small hand-made homes and helpers for the simulator and strategy tests (coordinates in metres).

#include "planner/home.h"
#include "planner/simulator.h"
#include "planner/strategy.h"
#include "planner/validation.h"

#include <QtGlobal>

#include <string>
#include <vector>

namespace musb::simtest {

inline Polygon rectangle(Real x0, Real y0, Real x1, Real y1)
{
    Polygon p;
    p.outer() = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
    return p;
}

inline Region region(std::string id, std::string cls, Polygon shape)
{
    Region r;
    r.id = std::move(id);
    r.name = r.id;
    r.classId = std::move(cls);
    r.polygon = std::move(shape);
    return r;
}

inline Doorway doorway(std::string k, std::string l, Point a, Point b)
{
    Doorway d;
    d.id = "door-" + k + "-" + l;
    d.between[0] = std::move(k);
    d.between[1] = std::move(l);
    d.a = a;
    d.b = b;
    return d;
}

inline ScheduleItem item(double startH, double endH, std::string region, bool available)
{
    ScheduleItem i;
    i.start = startH * 3600;
    i.end = endH * 3600;
    i.region = std::move(region);
    i.available = available;
    i.title = "test";
    return i;
}

inline Resident resident(std::string id, std::string room, std::vector<ScheduleItem> schedule = {})
{
    Resident r;
    r.id = std::move(id);
    r.name = r.id;
    r.room = std::move(room);
    r.schedule = std::move(schedule);
    return r;
}

inline std::vector<RoomClass> classes()
{
    return {{"common", "Common room", 0.35, false, ""},
            {"corridor", "Corridor", 0.05, false, ""},
            {"private", "Private room", 0.2, true, ""}};
}

/// Four 4 × 3 rooms around a ring: a (0–4 × 0–3, common) – b (4–8 × 0–3, corridor) – d (4–8 × 3–6,
/// private) – c (0–4 × 3–6, private); a and c share the wall y = 3 without a door.
/// Residents r1 in c, r2 in d; the robot starts in a.
inline Home ringHome()
{
    Home h;
    h.name = "ring";
    h.classes = classes();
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
    h.classes = classes();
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
