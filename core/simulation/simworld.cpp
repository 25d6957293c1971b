#include "simulation/simworld.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"
#include "planning/planner.h"
#include "simulation/simrandom.h"

#include <boost/geometry/algorithms/within.hpp>

#include <algorithm>
#include <cassert>
#include <limits>

namespace bg = boost::geometry;

namespace musb {

SimWorld::SimWorld(const Precomputation &pre)
    : m_pre(pre)
    , m_navigator(pre.floor(), pre.home())
    , m_sweeps(pre.floor(), pre.home().params.sensingRange)
{
    const Floor &f = floor();
    const Home &h = home();
    m_doors.resize(static_cast<size_t>(f.regionCount()));
    for (const Doorway &door : h.doorways) {
        const RegionIndex a = f.indexOf(door.between[0]);
        const RegionIndex b = f.indexOf(door.between[1]);
        const Point mid((door.a.x() + door.b.x()) / 2, (door.a.y() + door.b.y()) / 2);
        m_doors[static_cast<size_t>(a)].push_back({b, mid});
        m_doors[static_cast<size_t>(b)].push_back({a, mid});
    }
    for (RegionIndex r = 0; r < f.regionCount(); ++r) {
        // By hand: Boost's envelope trips -Wmaybe-uninitialized in GCC 12.
        const Ring &ring = f.polygon(r).outer();
        Box box(ring.front(), ring.front());
        Real radius = 0;
        for (const Point &v : ring) {
            box.min_corner() = Point(std::min(box.min_corner().x(), v.x()), std::min(box.min_corner().y(), v.y()));
            box.max_corner() = Point(std::max(box.max_corner().x(), v.x()), std::max(box.max_corner().y(), v.y()));
            radius = std::max(radius, distance(v, f.rep(r)));
        }
        m_boxes.push_back(box);
        m_radius.push_back(radius);
    }

    for (size_t i = 0; i < h.residents.size(); ++i) {
        const Resident &res = h.residents[i];
        SimResidentProfile p;
        p.room = f.indexOf(res.room);
        p.speed = res.speed;
        p.absent = pre.isAbsent(static_cast<int>(i));
        for (const ScheduleItem &item : res.itemsOn(pre.date()))
            p.appointments.push_back({item.start, item.end, f.indexOf(item.region), item.available});
        p.spareWeights = spareWeights(static_cast<int>(i));
        m_residents.push_back(std::move(p));
    }
}

const Home &SimWorld::home() const
{
    return m_pre.home();
}

const Floor &SimWorld::floor() const
{
    return m_pre.floor();
}

std::vector<Real> SimWorld::spareWeights(int resident) const
{
    // Eq. 7–9: the own room is a class of its own, the other private rooms form the private class.
    const Home &h = home();
    const Floor &f = floor();
    const RegionIndex own = f.indexOf(h.residents[static_cast<size_t>(resident)].room);
    const size_t classes = h.classes.size();
    std::vector<int> count(classes + 1, 0); // index `classes` = the own room
    std::vector<RegionIndex> classOf(static_cast<size_t>(f.regionCount()));
    for (RegionIndex r = 0; r < f.regionCount(); ++r) {
        classOf[static_cast<size_t>(r)] = r == own ? static_cast<int>(classes) : f.classOf(r);
        ++count[static_cast<size_t>(classOf[static_cast<size_t>(r)])];
    }
    std::vector<Real> classWeight(classes + 1, 0);
    Real total = 0;
    for (size_t c = 0; c <= classes; ++c) {
        if (count[c] == 0)
            continue;
        classWeight[c] = c == classes ? h.ownRoomWeight : h.classes[c].spareTimeWeight;
        total += classWeight[c];
    }
    std::vector<Real> weights(static_cast<size_t>(f.regionCount()), 0);
    for (RegionIndex r = 0; r < f.regionCount(); ++r) {
        const size_t c = static_cast<size_t>(classOf[static_cast<size_t>(r)]);
        weights[static_cast<size_t>(r)] = total > 0 ? classWeight[c] / total / count[c] : 0;
    }
    return weights;
}

Point SimWorld::randomPointIn(RegionIndex r, SimRandom &random) const
{
    const Box &box = m_boxes[static_cast<size_t>(r)];
    const Polygon &polygon = floor().polygon(r);
    for (int attempt = 0; attempt < 10000; ++attempt) {
        // Drawn one after the other: the order of a call's arguments is the compiler's (g++
        // took y first, clang x, so that a seed gave other runs with each). y first keeps g++'s.
        const Real y = random.uniform(box.min_corner().y(), box.max_corner().y());
        const Real x = random.uniform(box.min_corner().x(), box.max_corner().x());
        const Point p(x, y);
        if (bg::within(p, polygon))
            return p;
    }
    return floor().rep(r); // a sliver of a region: its representative point will do
}

const Matrix &SimWorld::distances(int resident) const
{
    return m_pre.walkingDistances(resident);
}

SimWorld::Hop SimWorld::nextHop(int resident, RegionIndex from, RegionIndex to, Seconds t) const
{
    const Floor &f = floor();
    const Matrix &d = distances(resident);
    Hop best;
    Real bestDistance = std::numeric_limits<Real>::infinity();
    for (RegionIndex n : f.neighbours(from)) {
        const Real via = d(from, n) + d(n, to);
        if (via < bestDistance) {
            bestDistance = via;
            best.next = n;
        }
    }
    // SPEC §14: the fastest lift or stairs she may take, a lift only while it runs.
    const Resident &who = home().residents[static_cast<size_t>(resident)];
    for (const ConnectorEdge &edge : f.connectorEdges(from)) {
        if ((edge.stairs && !who.stairs) || f.connectorOutOfService(edge.connector, t, t + edge.seconds))
            continue;
        const Real via = edge.metresAt(who.speed) + d(edge.to, to);
        if (via < bestDistance - 1e-9) {
            bestDistance = via;
            best = {edge.to, &edge};
        }
    }
    return best;
}

const Point &SimWorld::doorTowards(RegionIndex from, RegionIndex next, const Point &p) const
{
    const Door *best = nullptr;
    Real bestDistance = std::numeric_limits<Real>::infinity();
    for (const Door &door : m_doors[static_cast<size_t>(from)]) {
        if (door.other != next)
            continue;
        const Real d = distance(p, door.mid) + distance(door.mid, floor().rep(next));
        if (d < bestDistance) {
            bestDistance = d;
            best = &door;
        }
    }
    assert(best);
    return best->mid;
}

Route SimWorld::walk(int resident, RegionIndex from, const Point &p, RegionIndex to, const Point &q, Seconds t,
                     SimRandom &random) const
{
    const Floor &f = floor();
    const Real speed = m_residents[static_cast<size_t>(resident)].speed;
    Route route;
    route.append(p, from);
    RegionIndex region = from;
    Point at = p;
    Seconds clock = t;
    for (int hops = 0; region != to && hops < f.regionCount(); ++hops) {
        const Hop hop = nextHop(resident, region, to, clock);
        if (hop.next < 0)
            break; // unreachable: the caller only asks for reachable regions
        if (const ConnectorEdge *edge = hop.connector) {
            // To the door, the wait (lifts), the cabin or the stairs, out at the door above or below.
            const Point door = f.nearestInside(region, edge->fromDoor);
            route.append(f.pathInside(region, at, door), region);
            route.append(edge->fromDoor, region);
            const Seconds wait = edge->waitSeconds > 0 ? random.exponential(edge->waitSeconds) : 0;
            route.appendTimed(edge->fromDoor, region, speed * wait, false);
            route.appendTimed(edge->toDoor, region, speed * (edge->seconds - edge->waitSeconds), true);
            clock += wait + edge->seconds - edge->waitSeconds;
            region = hop.next;
            at = f.nearestInside(region, edge->toDoor);
            route.append(at, region);
            continue;
        }
        const RegionIndex next = hop.next;
        const Point &door = doorTowards(region, next, at);
        route.append(f.pathInside(region, at, door), region);
        route.append(door, region);
        if (speed > 0)
            clock += distance(at, door) / speed;
        region = next;
        at = door;
    }
    if (region == to) {
        route.append(f.pathInside(to, at, q), to);
        route.append(q, to);
    }
    return route;
}

} // namespace musb
