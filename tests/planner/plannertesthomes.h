#pragma once
// Homes built in code for the likelihood and planner tests: tiny ones whose numbers can be worked
// out by hand, and a corridor home of realistic size (no loader is needed).

#include "model/home.h"

#include <string>
#include <vector>

namespace musb::test {

inline Polygon rectangle(Real x0, Real y0, Real x1, Real y1)
{
    Polygon p;
    for (const auto &[x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}})
        p.outer().push_back(Point(x, y));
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

inline Region room(std::string id, std::string cls, Real x0, Real y0, Real x1, Real y1)
{
    return region(std::move(id), std::move(cls), rectangle(x0, y0, x1, y1));
}

inline Doorway doorway(std::string id, std::string k, std::string l, Point a, Point b, bool closed = false)
{
    Doorway d;
    d.id = std::move(id);
    d.between[0] = std::move(k);
    d.between[1] = std::move(l);
    d.a = a;
    d.b = b;
    d.closed = closed;
    return d;
}

/// A doorway between regions a and b, named after them ("door-a-b").
inline Doorway door(const std::string &a, const std::string &b, Point p, Point q, bool closed = false)
{
    return doorway("door-" + a + "-" + b, a, b, p, q, closed);
}

inline ScheduleItem item(Seconds start, Seconds end, std::string region, bool available = true,
                         std::string title = {})
{
    ScheduleItem i;
    i.start = start;
    i.end = end;
    i.region = std::move(region);
    i.available = available;
    i.title = std::move(title);
    return i;
}

inline Resident resident(std::string id, std::string room, std::vector<ScheduleItem> schedule = {},
                         Real speed = 0.15)
{
    Resident r;
    r.id = id;
    r.name = "Resident " + id;
    r.room = std::move(room);
    r.speed = speed;
    r.schedule = std::move(schedule);
    return r;
}

inline constexpr Seconds hm(int h, int m, int s = 0) { return h * 3600 + m * 60 + s; }

/// common 0.35, corridor 0.05, private privateWeight (the private class), dining 0.15; own room
/// 0.4. A test whose results depend on how often residents spend spare time in each other's rooms
/// names its private weight.
inline std::vector<RoomClass> standardClasses(Real privateWeight = 0.05)
{
    return {{"common", "Common room", 0.35, false, {}},
            {"corridor", "Corridor", 0.05, false, {}},
            {"private", "Private room", privateWeight, true, {}},
            {"dining", "Dining hall", 0.15, false, {}}};
}

/// Rooms of width × depth in a row along x, ids r0, r1, …, each joined to the next by a 1 m door
/// centred on the shared wall; classes[i] is room i's class. With 4 × 3 m rooms and the default
/// robot: rep(r_i) = (4i + 2, 1.5), len = 4 m, T^s = 2, T^d = 1, T^{d,cross} = 0.
inline Home rowHome(const std::vector<std::string> &classes, Real width = 4, Real depth = 3)
{
    Home home;
    home.name = "row";
    home.classes = standardClasses();
    for (size_t i = 0; i < classes.size(); ++i) {
        const Real x = static_cast<Real>(i) * width;
        home.regions.push_back(room("r" + std::to_string(i), classes[i], x, 0, x + width, depth));
        if (i > 0)
            home.doorways.push_back(door("r" + std::to_string(i - 1), "r" + std::to_string(i),
                                         Point(x, depth / 2 - 0.5), Point(x, depth / 2 + 0.5)));
    }
    home.robotStartRegion = "r0";
    return home;
}

/// A corridor of `segments` 6 × 2 m pieces along x (c0, c1, … open to each other), two 3 × 4 m
/// private rooms above each piece (p0a, p0b, p1a, …) and one 6 × 5 m room below each piece whose
/// class cycles through common, dining, common, other. One resident per private room up to
/// `residents`, each with meals, an activity and 2–4 appointments during which they must not be
/// disturbed, like the paper's simulation (§3).
inline Home corridorHome(int segments, int residents)
{
    Home home;
    home.name = "corridor";
    home.classes = standardClasses();
    home.classes.push_back({"other", "Other", 0.05, false, {}});
    std::vector<std::string> below;
    const char *belowClasses[] = {"common", "dining", "common", "other"};
    for (int i = 0; i < segments; ++i) {
        const Real x = 6.0 * i;
        const std::string c = "c" + std::to_string(i);
        home.regions.push_back(room(c, "corridor", x, 0, x + 6, 2));
        if (i > 0)
            home.doorways.push_back(door("c" + std::to_string(i - 1), c, Point(x, 0), Point(x, 2)));
        for (const char *side : {"a", "b"}) {
            const std::string p = "p" + std::to_string(i) + side;
            const Real px = x + (side[0] == 'a' ? 0 : 3);
            home.regions.push_back(room(p, "private", px, 2, px + 3, 6));
            home.doorways.push_back(door(c, p, Point(px + 1, 2), Point(px + 2, 2)));
        }
        const std::string b = "b" + std::to_string(i);
        home.regions.push_back(room(b, belowClasses[i % 4], x, -5, x + 6, 0));
        home.doorways.push_back(door(c, b, Point(x + 2.4, 0), Point(x + 3.6, 0)));
        below.push_back(b);
    }
    home.robotStartRegion = "b0";
    const std::string dining = "b1";
    for (int r = 0; r < residents && r < 2 * segments; ++r) {
        const std::string roomId = "p" + std::to_string(r / 2) + (r % 2 == 0 ? "a" : "b");
        std::vector<ScheduleItem> items = {item(hm(8, 0), hm(9, 0), dining, true, "Breakfast"),
                                           item(hm(12, 0), hm(13, 0), dining, true, "Lunch"),
                                           item(hm(18, 0), hm(19, 0), dining, true, "Dinner")};
        const std::string &activity = below[static_cast<size_t>((r * 3) % segments)];
        items.push_back(item(hm(10 + r % 2, 0), hm(11 + r % 2, 0), activity, true, "Activity"));
        const int appointments = 2 + r % 3;
        const Seconds starts[] = {hm(9, 20), hm(13, 40 + (r % 4) * 5), hm(15, 10 + (r % 3) * 10), hm(16, 30)};
        for (int a = 0; a < appointments; ++a) {
            const std::string &where = a % 2 == 0 ? roomId : below[static_cast<size_t>((r + a) % segments)];
            items.push_back(item(starts[a], starts[a] + 20 * 60 + (r % 5) * 300, where, false, "Do not disturb"));
        }
        home.residents.push_back(resident("r" + std::string(r < 10 ? "0" : "") + std::to_string(r), roomId, items));
    }
    return home;
}

/// Two storeys of the same plan: a 2 × 2 m hall (g0 below, u0 above) beside a 6 × 2 m room (g1
/// common below, u1 private above), each pair joined by a 1 m door. Lift A joins the halls, lift
/// B (if asked for) the rooms; stairs (20 s) join the rooms. Lifts: 5 s a level, 8 s a door, a
/// mean wait of 40 s. rep(g0) = rep(u0) = (1, 1): who stands there stands straight above.
inline Home twoLevelHome(bool liftB = true)
{
    Home home;
    home.name = "two levels";
    home.classes = standardClasses();
    home.levels = {{"L0", "Ground floor", 0, {}}, {"L1", "First floor", 3.2, {}}};
    for (const char *level : {"L0", "L1"}) {
        const bool up = level[1] == '1';
        Region hall = room(up ? "u0" : "g0", "corridor", 0, 0, 2, 2);
        Region side = room(up ? "u1" : "g1", up ? "private" : "common", 2, 0, 8, 2);
        hall.level = side.level = level;
        Doorway d = door(hall.id, side.id, Point(2, 0.5), Point(2, 1.5));
        d.level = level;
        home.regions.push_back(hall);
        home.regions.push_back(side);
        home.doorways.push_back(d);
    }
    const auto lift = [](std::string id, const std::string &below, const std::string &above, Point door) {
        Connector c;
        c.id = id;
        c.name = "Lift " + id.substr(id.size() - 1);
        c.stops = {{"L0", below, door}, {"L1", above, door}};
        return c;
    };
    home.connectors.push_back(lift("lift-a", "g0", "u0", Point(0.5, 1)));
    if (liftB)
        home.connectors.push_back(lift("lift-b", "g1", "u1", Point(7.5, 1)));
    Connector stairs;
    stairs.id = "stairs";
    stairs.name = "Stairs";
    stairs.kind = Connector::Kind::Stairs;
    stairs.seconds = 20;
    stairs.stops = {{"L0", "g1", Point(6, 1)}, {"L1", "u1", Point(6, 1)}};
    home.connectors.push_back(stairs);
    home.robotStartRegion = "g1";
    return home;
}

} // namespace musb::test
