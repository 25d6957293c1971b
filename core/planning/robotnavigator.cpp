#include "planning/robotnavigator.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"

#include <cassert>
#include <functional>
#include <limits>
#include <queue>

namespace musb {

namespace {

constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

/// The vertex of the drive's path closest to its door midpoint (the path passes through it).
size_t doorVertex(const DrivePath &drive, const Home &home)
{
    const Doorway &door = home.doorways[static_cast<size_t>(drive.doorway)];
    const Point mid((door.a.x() + door.b.x()) / 2, (door.a.y() + door.b.y()) / 2);
    size_t best = 0;
    Real bestDistance = kInfinity;
    for (size_t i = 0; i < drive.path.size(); ++i) {
        const Real d = distance(drive.path[i], mid);
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

} // namespace

RobotNavigator::RobotNavigator(const Floor &floor, const Home &home)
    : m_floor(floor)
    , m_speed(home.params.robotSpeed)
    , m_doorVertex(static_cast<size_t>(floor.regionCount()))
{
    for (RegionIndex k = 0; k < floor.regionCount(); ++k)
        for (const DrivePath &d : floor.drives(k))
            m_doorVertex[static_cast<size_t>(k)].push_back(d.isRide() ? d.rideVertex : doorVertex(d, home));
}

void RobotNavigator::search(RegionIndex from, Seconds t, std::vector<Real> &dist,
                            std::vector<RegionIndex> &prev) const
{
    const size_t n = static_cast<size_t>(m_floor.regionCount());
    dist.assign(n, kInfinity);
    prev.assign(n, -1);
    using Entry = std::pair<Real, RegionIndex>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    dist[static_cast<size_t>(from)] = 0;
    open.push({0, from});
    while (!open.empty()) {
        const auto [d, k] = open.top();
        open.pop();
        if (d > dist[static_cast<size_t>(k)])
            continue;
        for (const DrivePath &drive : m_floor.drives(k)) {
            const Real entered = d + drive.cross;
            if (!m_floor.robotAllowedAt(drive.to, t + entered / m_speed))
                continue;
            if (drive.isRide() && !m_floor.driveOpenAt(drive, t + d / m_speed))
                continue;
            const Real total = d + drive.length;
            if (total < dist[static_cast<size_t>(drive.to)]) {
                dist[static_cast<size_t>(drive.to)] = total;
                prev[static_cast<size_t>(drive.to)] = k;
                open.push({total, drive.to});
            }
        }
    }
}

std::vector<RegionIndex> RobotNavigator::route(RegionIndex from, RegionIndex to, Seconds t) const
{
    std::vector<Real> dist;
    std::vector<RegionIndex> prev;
    search(from, t, dist, prev);
    if (dist[static_cast<size_t>(to)] == kInfinity)
        return {};
    std::vector<RegionIndex> regions;
    for (RegionIndex r = to; r != -1; r = prev[static_cast<size_t>(r)])
        regions.insert(regions.begin(), r);
    return regions;
}

std::vector<bool> RobotNavigator::reachable(RegionIndex from, Seconds t) const
{
    std::vector<Real> dist;
    std::vector<RegionIndex> prev;
    search(from, t, dist, prev);
    std::vector<bool> result(dist.size());
    for (size_t r = 0; r < dist.size(); ++r)
        result[r] = dist[r] < kInfinity;
    return result;
}

const DrivePath *RobotNavigator::hop(RegionIndex k, RegionIndex l, Seconds t) const
{
    const DrivePath *best = nullptr;
    for (const DrivePath &d : m_floor.drives(k))
        if (d.to == l && (!best || d.length < best->length) && m_floor.driveOpenAt(d, t))
            best = &d;
    return best;
}

Route RobotNavigator::drive(RegionIndex k, RegionIndex l, const Point &p) const
{
    const DrivePath *d = m_floor.drive(k, l);
    assert(d);
    return drive(*d, p);
}

Route RobotNavigator::drive(const DrivePath &d, const Point &p, Seconds wait) const
{
    const RegionIndex k = d.from;
    const RegionIndex l = d.to;
    const std::vector<DrivePath> &drives = m_floor.drives(k);
    const auto i = static_cast<size_t>(&d - drives.data());
    assert(i < drives.size());
    const size_t door = m_doorVertex[static_cast<size_t>(k)][i];

    Route route;
    if (distance(p, m_floor.rep(k)) <= 1e-6) {
        for (size_t v = 0; v <= door; ++v)
            route.append(d.path[v], k);
    } else {
        route.append(m_floor.pathInside(k, p, d.path[door]), k);
        route.append(d.path[door], k); // pathInside may step onto the boundary near the door
    }
    size_t after = door + 1;
    if (d.isRide()) {
        // At the lift's door: the wait, then the cabin to the door on l's level (SPEC §14).
        route.appendTimed(d.path[door], k, m_speed * (wait < 0 ? d.waitSeconds : wait), false);
        route.appendTimed(d.path[d.doorVertex], k, m_speed * (d.rideSeconds - d.waitSeconds), true);
        after = d.doorVertex + 1;
    }
    for (size_t v = after; v < d.path.size(); ++v)
        route.append(d.path[v], l);
    return route;
}

} // namespace musb
