#pragma once
// Small hand-made homes for the studio's tests: every expected value follows from these numbers.

#include "document/homedocument.h"
#include "model/home.h"

#include <boost/geometry/algorithms/correct.hpp>

#include <initializer_list>
#include <utility>

namespace musb::test {

inline musb::Region rectRegion(const char *id, const char *cls, double x0, double y0, double x1, double y1)
{
    musb::Region r;
    r.id = id;
    r.name = id;
    r.classId = cls;
    r.polygon.outer() = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
    boost::geometry::correct(r.polygon);
    return r;
}

/// Two 4 m × 4 m rooms side by side: "a" = [0,4]×[0,4] (private), "b" = [4,8]×[0,4] (common),
/// sharing the wall x = 4 from (4,0) to (4,4); no doorway yet. One resident in "a".
inline doc::HomeDocument twoRooms()
{
    doc::HomeDocument d;
    musb::Home &h = d.home;
    h.name = "Two rooms";
    h.classes = {{"private", "Private room", 0.05, true, ""}, {"common", "Common room", 0.35, false, ""}};
    h.regions = {rectRegion("a", "private", 0, 0, 4, 4), rectRegion("b", "common", 4, 0, 8, 4)};
    h.robotStartRegion = "b";
    musb::Resident r;
    r.id = "r01";
    r.name = "Alice";
    r.room = "a";
    h.residents = {r};
    return d;
}

} // namespace musb::test
