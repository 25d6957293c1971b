#pragma once
// The floor as the planner sees it (SPEC §3): regions with area and representative point, the
// doorway graph, drive paths through doorway midpoints, all-pairs distances, T^s, T^d, T^{d,cross}.
// Built once from a validated Home; afterwards read-only and cheap to query.

#include "model/home.h"
#include "model/types.h"

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace musb {

/// A drive k→l: rep(k) → door midpoint → rep(l), each leg the shortest path inside its region.
struct DrivePath final
{
    RegionIndex from = -1;
    RegionIndex to = -1;
    int doorway = -1;      ///< index into Home::doorways of the door used (the shortest)
    Polyline path;         ///< from rep(from) to rep(to), through the door midpoint
    Real length = 0;       ///< len(k,l)
    Real cross = 0;        ///< cross(k,l): length of the first leg, up to the door midpoint
    int steps = 1;         ///< T^d_kl = max(1, ⌈len / v_robot / Δt⌉)
    int crossSteps = 0;    ///< T^{d,cross}_kl = min(T^d − 1, ⌊cross / v_robot / Δt⌋)
    size_t doorVertex = 0; ///< the index in path of the door midpoint, `cross` along it

    /// The door midpoint, where the drive crosses into `to`.
    const Point &door() const { return path[doorVertex]; }
};

class Floor final
{
public:
    /// home must have passed validate() without errors.
    explicit Floor(const Home &home);

    int regionCount() const { return static_cast<int>(m_area.size()); }
    const std::string &regionId(RegionIndex r) const { return m_ids[static_cast<size_t>(r)]; }
    RegionIndex indexOf(const std::string &id) const; ///< -1 if unknown
    const Polygon &polygon(RegionIndex r) const { return m_polygons[static_cast<size_t>(r)]; }
    Real area(RegionIndex r) const { return m_area[static_cast<size_t>(r)]; }
    /// rep(R): the centroid if inside R, else a point on the surface.
    const Point &rep(RegionIndex r) const { return m_rep[static_cast<size_t>(r)]; }
    /// Index of the region's class in Home::classes.
    int classOf(RegionIndex r) const { return m_class[static_cast<size_t>(r)]; }

    /// Regions sharing a doorway with r (closed doorways included: residents pass them),
    /// sorted by region id.
    const std::vector<RegionIndex> &neighbours(RegionIndex r) const
    {
        return m_neighbours[static_cast<size_t>(r)];
    }
    /// The drives the robot may take out of r (closed doorways excluded), sorted by target id:
    /// the order in which backward induction breaks ties between drives.
    const std::vector<DrivePath> &drives(RegionIndex r) const { return m_drives[static_cast<size_t>(r)]; }
    /// The drive k→l, or nullptr if l is not a robot neighbour of k.
    const DrivePath *drive(RegionIndex k, RegionIndex l) const;

    /// d(R1,R2) over the doorway graph with edge weights len(k,l), closed doors included
    /// (the motion model of Eq. 1–2); infinity when unreachable, 0 on the diagonal.
    Real distance(RegionIndex a, RegionIndex b) const { return m_distance(a, b); }
    const Matrix &distances() const { return m_distance; }
    /// Shortest robot-drive distance (closed doors excluded); infinity when unreachable.
    Real robotDistance(RegionIndex a, RegionIndex b) const { return m_robotDistance(a, b); }

    /// T^s_k = max(1, ⌈A_k · search_seconds_per_m2 / Δt⌉).
    int searchSteps(RegionIndex r) const { return m_searchSteps[static_cast<size_t>(r)]; }

    /// Whether the robot may enter, rest or search in r at time t (robot_allowed, robot_quiet).
    bool robotAllowedAt(RegionIndex r, Seconds t) const;

    /// The region containing p (covered_by), or -1.
    RegionIndex regionAt(const Point &p) const;
    /// Whether the segment a–b lies inside the floor (the union of regions) — line of sight.
    bool insideFloor(const Point &a, const Point &b) const;
    /// Shortest path from a to b inside region r (both points in r); straight if visible.
    Polyline pathInside(RegionIndex r, const Point &a, const Point &b) const;

    /// Connected components of the doorway graph (closed doors included), one label per region.
    const std::vector<int> &components() const { return m_component; }

    /// The wall segments: region edges with the doorway openings cut out (shared walls included).
    const std::vector<Segment> &walls() const;

private:
    struct Index; ///< point location, walls and in-region paths; immutable, so copies share it
    void buildDrives(const Home &home);
    void buildDistances();
    void buildComponents();
    bool insideSomeRegion(const Point &p, Real tolerance) const;

    std::shared_ptr<const Index> m_index;
    std::unordered_map<std::string, RegionIndex> m_lookup;
    /// Per region: neighbour → shortest len over all its doorways (closed ones included).
    std::vector<std::unordered_map<RegionIndex, Real>> m_allLength;
    std::vector<std::string> m_ids;
    std::vector<Polygon> m_polygons;
    std::vector<Real> m_area;
    std::vector<Point> m_rep;
    std::vector<int> m_class;
    std::vector<std::vector<RegionIndex>> m_neighbours;
    std::vector<std::vector<DrivePath>> m_drives;
    std::vector<int> m_searchSteps;
    std::vector<bool> m_robotAllowed;
    std::vector<std::vector<TimeWindow>> m_robotQuiet;
    std::vector<int> m_component;
    Matrix m_distance;
    Matrix m_robotDistance;
};

} // namespace musb
