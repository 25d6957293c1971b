#include "model/floor.h"

#include "model/geometry.h"
#include "model/regionpaths.h"
#include "model/wallindex.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/centroid.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/point_on_surface.hpp>
#include <boost/geometry/algorithms/within.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace musb {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct Floor::Index final
{
    std::vector<RegionPaths> paths;
    std::vector<WallIndex> walls; ///< per level
    bgi::rtree<std::pair<Box, int>, bgi::rstar<16>> regions;
};

namespace {

constexpr Real kInfinity = std::numeric_limits<Real>::infinity();
/// Points this close to a region count as inside it for line of sight (rounding of rep points,
/// positions interpolated along a path).
constexpr Real kInsideTolerance = 1e-6;

Point representativePoint(const Polygon &polygon)
{
    if (openVertices(polygon.outer()).size() < 3)
        return polygon.outer().empty() ? Point(0, 0) : polygon.outer().front();
    Point c;
    bg::centroid(polygon, c);
    if (bg::within(c, polygon))
        return c;
    Point p;
    bg::point_on_surface(polygon, p);
    return p;
}

using Adjacency = std::vector<std::vector<std::pair<int, Real>>>;

/// Dijkstra from every source (Floyd–Warshall's n³ is too slow for 500 regions); one heap
/// and one distance row reused across sources.
Matrix allPairs(const Adjacency &adjacency)
{
    const int n = static_cast<int>(adjacency.size());
    Matrix d(n, n);
    using Item = std::pair<Real, int>;
    std::vector<Item> heap;
    std::vector<Real> row(static_cast<size_t>(n));
    for (int s = 0; s < n; ++s) {
        std::fill(row.begin(), row.end(), kInfinity);
        row[static_cast<size_t>(s)] = 0;
        heap.assign(1, Item(0, s));
        while (!heap.empty()) {
            std::pop_heap(heap.begin(), heap.end(), std::greater<Item>());
            const auto [du, u] = heap.back();
            heap.pop_back();
            if (du > row[static_cast<size_t>(u)])
                continue;
            for (const auto &[v, w] : adjacency[static_cast<size_t>(u)])
                if (du + w < row[static_cast<size_t>(v)]) {
                    row[static_cast<size_t>(v)] = du + w;
                    heap.emplace_back(du + w, v);
                    std::push_heap(heap.begin(), heap.end(), std::greater<Item>());
                }
        }
        std::copy(row.begin(), row.end(), d.row(s).data());
    }
    return d;
}

} // namespace

Floor::Floor(const Home &home)
{
    auto index = std::make_shared<Index>();
    const size_t n = home.regions.size();
    m_levelCount = home.levelCount();
    for (int l = 0; l < m_levelCount; ++l) {
        m_levelIds.push_back(home.levels.empty() ? home.firstLevelId() : home.levels[static_cast<size_t>(l)].id);
        m_levelNames.push_back(home.levelName(l));
    }
    for (const Connector &c : home.connectors) {
        m_connectorIds.push_back(c.id);
        m_connectorNames.push_back(c.name.empty() ? c.id : c.name);
    }
    std::vector<std::pair<Box, int>> boxes;
    for (size_t r = 0; r < n; ++r) {
        const Region &region = home.regions[r];
        m_level.push_back(std::max(0, home.levelIndex(region.level)));
        Polygon polygon = region.polygon;
        bg::correct(polygon);
        m_lookup.emplace(region.id, static_cast<RegionIndex>(r));
        m_ids.push_back(region.id);
        m_area.push_back(std::abs(bg::area(polygon)));
        m_rep.push_back(representativePoint(polygon));
        int cls = -1;
        for (size_t c = 0; c < home.classes.size(); ++c)
            if (home.classes[c].id == region.classId)
                cls = static_cast<int>(c);
        m_class.push_back(cls);
        m_robotAllowed.push_back(region.robotAllowed);
        m_robotQuiet.push_back(region.robotQuiet);
        const Real seconds = m_area.back() * home.params.searchSecondsPerM2;
        m_searchSteps.push_back(home.params.dt > 0 ? std::max(1, ceilSteps(seconds / home.params.dt)) : 1);
        if (!polygon.outer().empty())
            boxes.emplace_back(boundingBox(openVertices(polygon.outer())), static_cast<int>(r));
        index->paths.emplace_back(polygon);
        m_polygons.push_back(std::move(polygon));
    }
    index->regions = decltype(index->regions)(boxes);
    if (m_levelCount == 1) {
        std::vector<Segment> openings;
        for (const Doorway &door : home.doorways)
            if (!door.closed) // a closed door blocks the view as much as a wall
                openings.emplace_back(door.a, door.b);
        index->walls.emplace_back(m_polygons, openings);
    } else {
        for (int l = 0; l < m_levelCount; ++l) {
            std::vector<Polygon> polygons;
            for (size_t r = 0; r < n; ++r)
                if (m_level[r] == l)
                    polygons.push_back(m_polygons[r]);
            std::vector<Segment> openings;
            for (const Doorway &door : home.doorways)
                if (!door.closed && std::max(0, home.levelIndex(door.level)) == l)
                    openings.emplace_back(door.a, door.b);
            index->walls.emplace_back(polygons, openings);
        }
    }
    m_index = std::move(index);

    buildDrives(home);
    buildConnectors(home);
    buildDistances();
    buildComponents();
}

void Floor::buildDrives(const Home &home)
{
    const size_t n = m_ids.size();
    m_neighbours.assign(n, {});
    m_drives.assign(n, {});
    // Per ordered pair: the shortest drive over open doors (robot) and over all doors (residents).
    std::vector<std::unordered_map<int, DrivePath>> open(n);
    m_allLength.assign(n, {});
    const Real metresPerStep = home.params.robotSpeed * home.params.dt;
    for (size_t i = 0; i < home.doorways.size(); ++i) {
        const Doorway &door = home.doorways[i];
        const RegionIndex k = indexOf(door.between[0]);
        const RegionIndex l = indexOf(door.between[1]);
        if (k < 0 || l < 0 || k == l)
            continue; // validate() reports it; a Floor only skips it
        const Point mid((door.a.x() + door.b.x()) / 2, (door.a.y() + door.b.y()) / 2);
        const Polyline legK = pathInside(k, m_rep[static_cast<size_t>(k)], mid);
        const Polyline legL = pathInside(l, mid, m_rep[static_cast<size_t>(l)]);
        for (const auto &[from, to, first, second] :
             {std::tuple{k, l, &legK, &legL}, std::tuple{l, k, &legL, &legK}}) {
            DrivePath drive;
            drive.from = from;
            drive.to = to;
            drive.doorway = static_cast<int>(i);
            const bool forward = from == k;
            for (const Polyline *leg : {first, second}) {
                Polyline oriented = *leg;
                if (!forward)
                    std::reverse(oriented.begin(), oriented.end());
                for (const Point &p : oriented)
                    appendDistinct(drive.path, p);
                if (leg == first)
                    drive.doorVertex = drive.path.size() - 1;
            }
            drive.cross = length(*first);
            drive.length = length(drive.path);
            if (metresPerStep > 0) {
                drive.steps = std::max(1, ceilSteps(drive.length / metresPerStep));
                drive.crossSteps = std::max(0, std::min(drive.steps - 1, floorSteps(drive.cross / metresPerStep)));
            }
            auto &all = m_allLength[static_cast<size_t>(from)];
            const auto known = all.find(to);
            if (known == all.end() || drive.length < known->second)
                all[to] = drive.length;
            if (door.closed)
                continue;
            auto &best = open[static_cast<size_t>(from)];
            const auto it = best.find(to);
            if (it == best.end() || drive.length < it->second.length)
                best[to] = std::move(drive);
        }
    }
    const auto byId = [this](RegionIndex x, RegionIndex y) { return m_ids[static_cast<size_t>(x)] < m_ids[static_cast<size_t>(y)]; };
    for (size_t r = 0; r < n; ++r) {
        for (const auto &[to, len] : m_allLength[r])
            m_neighbours[r].push_back(to);
        std::sort(m_neighbours[r].begin(), m_neighbours[r].end(), byId);
        for (auto &[to, drive] : open[r])
            m_drives[r].push_back(std::move(drive));
        std::sort(m_drives[r].begin(), m_drives[r].end(),
                  [&](const DrivePath &x, const DrivePath &y) { return byId(x.to, y.to); });
    }
}

void Floor::buildConnectors(const Home &home)
{
    if (home.connectors.empty())
        return;
    const size_t n = m_ids.size();
    m_connectorEdges.assign(n, {});
    const Real speed = home.params.robotSpeed;
    const Real metresPerStep = speed * home.params.dt;
    for (size_t c = 0; c < home.connectors.size(); ++c) {
        const Connector &connector = home.connectors[c];
        m_outOfService.push_back(connector.isLift() ? connector.outOfService : std::vector<TimeWindow>{});
        for (size_t i = 0; i < connector.stops.size(); ++i) {
            for (size_t j = 0; j < connector.stops.size(); ++j) {
                const ConnectorStop &a = connector.stops[i];
                const ConnectorStop &b = connector.stops[j];
                const RegionIndex k = indexOf(a.region);
                const RegionIndex l = indexOf(b.region);
                const int levelA = home.levelIndex(a.level);
                const int levelB = home.levelIndex(b.level);
                if (i == j || k < 0 || l < 0 || k == l || levelA < 0 || levelB < 0 || levelA == levelB)
                    continue; // validate() reports it; a Floor only skips it
                // The door may lie just outside its region (SPEC §14: within 0.5 m): walk to the
                // nearest point of the region, then step to the door.
                const Point doorA = m_index->paths[static_cast<size_t>(k)].nearestCovered(a.door);
                const Point doorB = m_index->paths[static_cast<size_t>(l)].nearestCovered(b.door);
                Polyline legK = pathInside(k, m_rep[static_cast<size_t>(k)], doorA);
                appendDistinct(legK, a.door);
                Polyline legL{b.door};
                for (const Point &p : pathInside(l, doorB, m_rep[static_cast<size_t>(l)]))
                    appendDistinct(legL, p);
                ConnectorEdge edge;
                edge.from = k;
                edge.to = l;
                edge.connector = static_cast<int>(c);
                edge.fromDoor = a.door;
                edge.toDoor = b.door;
                edge.walk = length(legK) + length(legL);
                edge.seconds = connector.expectedSeconds(levelA, levelB);
                edge.waitSeconds = connector.isLift() ? connector.meanWaitSeconds : 0;
                edge.stairs = !connector.isLift();
                m_connectorEdges[static_cast<size_t>(k)].push_back(edge);
                if (!connector.isLift() || !connector.robotAllowed)
                    continue; // the robot never takes the stairs
                DrivePath drive;
                drive.from = k;
                drive.to = l;
                drive.connector = static_cast<int>(c);
                drive.path = legK;
                drive.rideVertex = drive.path.size() - 1;
                // Both doors are kept even where they coincide in plan: they lie on two levels.
                drive.path.insert(drive.path.end(), legL.begin(), legL.end());
                drive.doorVertex = drive.rideVertex + 1;
                drive.boardSeconds = speed > 0 ? length(legK) / speed : 0;
                drive.rideSeconds = edge.seconds;
                drive.waitSeconds = edge.waitSeconds;
                drive.rideLength = speed * edge.seconds;
                drive.cross = length(legK) + drive.rideLength;
                drive.length = edge.walk + drive.rideLength;
                if (metresPerStep > 0) {
                    drive.steps = std::max(1, ceilSteps(drive.length / metresPerStep));
                    drive.crossSteps = std::max(0, std::min(drive.steps - 1, floorSteps(drive.cross / metresPerStep)));
                }
                m_drives[static_cast<size_t>(k)].push_back(std::move(drive));
            }
        }
    }
    // Drives by target id, then the shortest first (lifts may join the same two regions).
    for (auto &drives : m_drives)
        std::stable_sort(drives.begin(), drives.end(), [this](const DrivePath &x, const DrivePath &y) {
            const std::string &a = m_ids[static_cast<size_t>(x.to)];
            const std::string &b = m_ids[static_cast<size_t>(y.to)];
            return a < b || (a == b && x.length < y.length);
        });
}

Matrix Floor::walkingDistances(Real speed, bool stairs) const
{
    const size_t n = m_ids.size();
    Adjacency all(n);
    for (size_t r = 0; r < n; ++r) {
        for (RegionIndex to : m_neighbours[r])
            all[r].emplace_back(to, m_allLength[r].at(to));
        for (const ConnectorEdge &edge : connectorEdges(static_cast<RegionIndex>(r)))
            if (stairs || !edge.stairs)
                all[r].emplace_back(edge.to, edge.metresAt(speed));
    }
    return allPairs(all);
}

void Floor::buildDistances()
{
    const size_t n = m_ids.size();
    Adjacency all(n), robot(n);
    for (size_t r = 0; r < n; ++r) {
        for (RegionIndex to : m_neighbours[r])
            all[r].emplace_back(to, m_allLength[r].at(to));
        for (const DrivePath &drive : m_drives[r])
            robot[r].emplace_back(drive.to, drive.length);
    }
    if (m_connectorEdges.empty()) {
        m_distance = allPairs(all);
    } else {
        m_distance = walkingDistances(Resident{}.speed, true);
        all.clear(); // never equal to the robot's graph: it has the lifts
    }
    // Without closed doors both graphs are the same: spare the second all-pairs run.
    m_robotDistance = all == robot ? m_distance : allPairs(robot);
}

void Floor::buildComponents()
{
    const size_t n = m_ids.size();
    m_component.assign(n, -1);
    int label = 0;
    for (size_t s = 0; s < n; ++s) {
        if (m_component[s] >= 0)
            continue;
        std::vector<RegionIndex> stack{static_cast<RegionIndex>(s)};
        m_component[s] = label;
        while (!stack.empty()) {
            const RegionIndex u = stack.back();
            stack.pop_back();
            const auto visit = [&](RegionIndex v) {
                if (m_component[static_cast<size_t>(v)] < 0) {
                    m_component[static_cast<size_t>(v)] = label;
                    stack.push_back(v);
                }
            };
            for (RegionIndex v : m_neighbours[static_cast<size_t>(u)])
                visit(v);
            for (const ConnectorEdge &edge : connectorEdges(u))
                visit(edge.to);
        }
        ++label;
    }
}

RegionIndex Floor::indexOf(const std::string &id) const
{
    const auto it = m_lookup.find(id);
    return it == m_lookup.end() ? -1 : it->second;
}

const DrivePath *Floor::drive(RegionIndex k, RegionIndex l, int connector) const
{
    for (const DrivePath &d : m_drives[static_cast<size_t>(k)])
        if (d.to == l && (connector == -2 || d.connector == connector))
            return &d;
    return nullptr;
}

bool Floor::connectorOutOfService(int connector, Seconds start, Seconds end) const
{
    if (connector < 0 || static_cast<size_t>(connector) >= m_outOfService.size())
        return false;
    for (const TimeWindow &w : m_outOfService[static_cast<size_t>(connector)])
        if (w.start < std::max(end, start + 1e-9) && start < w.end)
            return true;
    return false;
}

bool Floor::driveOpenAt(const DrivePath &drive, Seconds t) const
{
    if (!drive.isRide())
        return true;
    const Seconds board = t + drive.boardSeconds;
    return !connectorOutOfService(drive.connector, board, board + drive.rideSeconds);
}

bool Floor::hasOutOfService() const
{
    return std::any_of(m_outOfService.begin(), m_outOfService.end(),
                       [](const std::vector<TimeWindow> &w) { return !w.empty(); });
}

bool Floor::robotAllowedAt(RegionIndex r, Seconds t) const
{
    if (!m_robotAllowed[static_cast<size_t>(r)])
        return false;
    const auto &quiet = m_robotQuiet[static_cast<size_t>(r)];
    return std::none_of(quiet.begin(), quiet.end(), [t](const TimeWindow &w) { return w.contains(t); });
}

RegionIndex Floor::regionAt(const Point &p, int level) const
{
    // Lowest index among the regions covering p, so that a point on a shared edge is deterministic.
    RegionIndex found = -1;
    for (auto it = m_index->regions.qbegin(bgi::intersects(p)); it != m_index->regions.qend(); ++it)
        if ((found < 0 || it->second < found) && m_level[static_cast<size_t>(it->second)] == level &&
            bg::covered_by(p, m_polygons[static_cast<size_t>(it->second)]))
            found = it->second;
    return found;
}

bool Floor::insideSomeRegion(const Point &p, Real tolerance, int level) const
{
    const Box box(Point(p.x() - tolerance, p.y() - tolerance), Point(p.x() + tolerance, p.y() + tolerance));
    for (auto it = m_index->regions.qbegin(bgi::intersects(box)); it != m_index->regions.qend(); ++it)
        if (m_level[static_cast<size_t>(it->second)] == level &&
            m_index->paths[static_cast<size_t>(it->second)].covers(p, tolerance))
            return true;
    return false;
}

bool Floor::insideFloor(const Point &a, const Point &b, int level) const
{
    if (level < 0 || level >= m_levelCount)
        return false;
    if (!insideSomeRegion(a, kInsideTolerance, level) || !insideSomeRegion(b, kInsideTolerance, level))
        return false;
    std::vector<Real> cuts;
    if (!m_index->walls[static_cast<size_t>(level)].clear(a, b, cuts))
        return false;
    if (cuts.empty())
        return true; // no wall crossed or touched: a–b cannot leave the union of the regions
    // A wall end lies on a–b (a door jamb, a corner): check each piece between such points.
    cuts.push_back(0);
    cuts.push_back(1);
    std::sort(cuts.begin(), cuts.end());
    for (size_t i = 1; i < cuts.size(); ++i)
        if (cuts[i] - cuts[i - 1] > 1e-12 &&
            !insideSomeRegion(lerp(a, b, 0.5 * (cuts[i - 1] + cuts[i])), kInsideTolerance, level))
            return false;
    return true;
}

Point Floor::nearestInside(RegionIndex r, const Point &p) const
{
    return m_index->paths[static_cast<size_t>(r)].nearestCovered(p);
}

Polyline Floor::pathInside(RegionIndex r, const Point &a, const Point &b) const
{
    return m_index->paths[static_cast<size_t>(r)].shortestPath(a, b);
}

const std::vector<Segment> &Floor::walls(int level) const
{
    return m_index->walls[static_cast<size_t>(std::clamp(level, 0, m_levelCount - 1))].walls();
}

} // namespace musb
