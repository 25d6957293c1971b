#pragma once
// Small hand-made homes for the floor and validation tests (coordinates in metres).

#include "../plannertesthomes.h"

#include "model/home.h"

#include <string>
#include <vector>

namespace musb::floortest {

// The planner tests' shapes, regions, doorways and room classes.
using test::doorway;
using test::rectangle;
using test::region;
using test::standardClasses;

inline Polygon polygon(std::vector<Point> points)
{
    Polygon p;
    points.push_back(points.front());
    p.outer().assign(points.begin(), points.end());
    return p;
}

/// Three 4 × 3 rooms in a row (x 0–4, 4–8, 8–12); 1 m doors at x = 4 (y 1–2) and x = 8 (y 0–1).
inline Home threeRooms()
{
    Home h;
    h.classes = standardClasses();
    h.regions = {region("a", "common", rectangle(0, 0, 4, 3)), region("b", "corridor", rectangle(4, 0, 8, 3)),
                 region("c", "common", rectangle(8, 0, 12, 3))};
    h.doorways = {doorway("d-ab", "a", "b", {4, 1}, {4, 2}), doorway("d-bc", "b", "c", {8, 0}, {8, 1})};
    h.robotStartRegion = "a";
    return h;
}

inline ScheduleItem item(Seconds start, Seconds end, std::string region, std::string title)
{
    return test::item(start, end, std::move(region), true, std::move(title));
}

/// A valid home: games, hall (corridor), private rooms p1 (east) and p2 (north of hall),
/// residents r1 in p1 and r2 in p2. validate() finds nothing wrong with it.
inline Home careHome()
{
    Home h;
    h.name = "test home";
    h.classes = standardClasses();
    h.regions = {region("games", "common", rectangle(0, 0, 4, 3)), region("hall", "corridor", rectangle(4, 0, 8, 3)),
                 region("p1", "private", rectangle(8, 0, 12, 3)), region("p2", "private", rectangle(4, 3, 8, 6))};
    h.doorways = {doorway("d1", "games", "hall", {4, 1}, {4, 2}), doorway("d2", "hall", "p1", {8, 1}, {8, 2}),
                  doorway("d3", "hall", "p2", {5, 3}, {6, 3})};
    h.robotStartRegion = "games";
    Resident r1;
    r1.id = "r1";
    r1.name = "Alice";
    r1.room = "p1";
    r1.schedule = {item(8 * 3600, 9 * 3600, "games", "Breakfast"), item(12 * 3600, 13 * 3600, "games", "Lunch")};
    Resident r2 = r1;
    r2.id = "r2";
    r2.name = "Bob";
    r2.room = "p2";
    h.residents = {r1, r2};
    return h;
}

/// A rows × columns grid of 4 × 3 rooms, each joined to its east and north neighbour by a 1 m door.
inline Home gridHome(int rows, int columns)
{
    Home h;
    h.classes = standardClasses();
    const auto id = [](int i, int j) { return "g" + std::to_string(i) + "_" + std::to_string(j); };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            const Real x = 4.0 * j, y = 3.0 * i;
            h.regions.push_back(region(id(i, j), "common", rectangle(x, y, x + 4, y + 3)));
            if (j + 1 < columns)
                h.doorways.push_back(doorway("e" + id(i, j), id(i, j), id(i, j + 1), {x + 4, y + 1}, {x + 4, y + 2}));
            if (i + 1 < rows)
                h.doorways.push_back(doorway("n" + id(i, j), id(i, j), id(i + 1, j), {x + 1.5, y + 3}, {x + 2.5, y + 3}));
        }
    h.robotStartRegion = id(0, 0);
    return h;
}

} // namespace musb::floortest
