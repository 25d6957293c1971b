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
    WallIndex walls;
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
    std::vector<std::pair<Box, int>> boxes;
    for (size_t r = 0; r < n; ++r) {
        const Region &region = home.regions[r];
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
    std::vector<Segment> openings;
    for (const Doorway &door : home.doorways)
        if (!door.closed) // a closed door blocks the view as much as a wall
            openings.emplace_back(door.a, door.b);
    index->walls = WallIndex(m_polygons, openings);
    m_index = std::move(index);

    buildDrives(home);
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
    m_distance = allPairs(all);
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
            for (RegionIndex v : m_neighbours[static_cast<size_t>(u)])
                if (m_component[static_cast<size_t>(v)] < 0) {
                    m_component[static_cast<size_t>(v)] = label;
                    stack.push_back(v);
                }
        }
        ++label;
    }
}

RegionIndex Floor::indexOf(const std::string &id) const
{
    const auto it = m_lookup.find(id);
    return it == m_lookup.end() ? -1 : it->second;
}

const DrivePath *Floor::drive(RegionIndex k, RegionIndex l) const
{
    for (const DrivePath &d : m_drives[static_cast<size_t>(k)])
        if (d.to == l)
            return &d;
    return nullptr;
}

bool Floor::robotAllowedAt(RegionIndex r, Seconds t) const
{
    if (!m_robotAllowed[static_cast<size_t>(r)])
        return false;
    const auto &quiet = m_robotQuiet[static_cast<size_t>(r)];
    return std::none_of(quiet.begin(), quiet.end(), [t](const TimeWindow &w) { return w.contains(t); });
}

RegionIndex Floor::regionAt(const Point &p) const
{
    // Lowest index among the regions covering p, so that a point on a shared edge is deterministic.
    RegionIndex found = -1;
    for (auto it = m_index->regions.qbegin(bgi::intersects(p)); it != m_index->regions.qend(); ++it)
        if ((found < 0 || it->second < found) && bg::covered_by(p, m_polygons[static_cast<size_t>(it->second)]))
            found = it->second;
    return found;
}

bool Floor::insideSomeRegion(const Point &p, Real tolerance) const
{
    const Box box(Point(p.x() - tolerance, p.y() - tolerance), Point(p.x() + tolerance, p.y() + tolerance));
    for (auto it = m_index->regions.qbegin(bgi::intersects(box)); it != m_index->regions.qend(); ++it)
        if (m_index->paths[static_cast<size_t>(it->second)].covers(p, tolerance))
            return true;
    return false;
}

bool Floor::insideFloor(const Point &a, const Point &b) const
{
    if (!insideSomeRegion(a, kInsideTolerance) || !insideSomeRegion(b, kInsideTolerance))
        return false;
    std::vector<Real> cuts;
    if (!m_index->walls.clear(a, b, cuts))
        return false;
    if (cuts.empty())
        return true; // no wall crossed or touched: a–b cannot leave the union of the regions
    // A wall end lies on a–b (a door jamb, a corner): check each piece between such points.
    cuts.push_back(0);
    cuts.push_back(1);
    std::sort(cuts.begin(), cuts.end());
    for (size_t i = 1; i < cuts.size(); ++i)
        if (cuts[i] - cuts[i - 1] > 1e-12 && !insideSomeRegion(lerp(a, b, 0.5 * (cuts[i - 1] + cuts[i])), kInsideTolerance))
            return false;
    return true;
}

Polyline Floor::pathInside(RegionIndex r, const Point &a, const Point &b) const
{
    return m_index->paths[static_cast<size_t>(r)].shortestPath(a, b);
}

const std::vector<Segment> &Floor::walls() const
{
    return m_index->walls.walls();
}

} // namespace musb
