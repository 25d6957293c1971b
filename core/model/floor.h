#pragma once
// The floor as the planner sees it (SPEC §3, §14): regions with area and representative point on
// their levels, the doorway graph joined across levels by lifts and stairs, drive paths through
// doorway midpoints or lift doors, all-pairs distances, T^s, T^d, T^{d,cross}.
// Built once from a validated Home; afterwards read-only and cheap to query.

#include "model/home.h"
#include "model/types.h"

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace musb {

/// A drive k→l: rep(k) → door midpoint → rep(l), each leg the shortest path inside its region.
/// A lift ride is a drive too (SPEC §14): rep(k) → the lift's door on k's level, the ride, the
/// door on l's level → rep(l); its length counts the ride as the metres the robot would drive in
/// that time, so that steps, distances and costs stay in one unit.
struct DrivePath final
{
    RegionIndex from = -1;
    RegionIndex to = -1;
    int doorway = -1;      ///< index into Home::doorways of the door used (the shortest); -1 for a ride
    int connector = -1;    ///< index into Home::connectors for a lift ride, else -1
    Polyline path;         ///< from rep(from) to rep(to), through the door midpoint (or both lift doors)
    Real length = 0;       ///< len(k,l)
    Real cross = 0;        ///< cross(k,l): length of the first leg, up to the door midpoint
    int steps = 1;         ///< T^d_kl = max(1, ⌈len / v_robot / Δt⌉)
    int crossSteps = 0;    ///< T^{d,cross}_kl = min(T^d − 1, ⌊cross / v_robot / Δt⌋)
    size_t doorVertex = 0; ///< the index in path of the door midpoint, `cross` along it
    /// Rides: path[rideVertex] is the lift's door on k's level, path[rideVertex + 1] (= door())
    /// the one on l's; the segment between them is the ride, not a line on any floor.
    size_t rideVertex = 0;
    Real boardSeconds = 0; ///< rides: from rep(k) to the lift's door, when the ride begins
    Real rideSeconds = 0;  ///< rides: the expected wait, doors and travel (SPEC §14)
    Real waitSeconds = 0;  ///< rides: the expected wait, the part the simulator draws
    Real rideLength = 0;   ///< rides: the part of length that is the ride (robot speed × rideSeconds)

    bool isRide() const { return connector >= 0; }
    /// The door midpoint, where the drive crosses into `to`.
    const Point &door() const { return path[doorVertex]; }
    /// The metres driven on the floor (a ride's time left out).
    Real floorLength() const { return length - rideLength; }
};

/// A lift or staircase between two regions, as residents use it (both ways are listed).
struct ConnectorEdge final
{
    RegionIndex from = -1;
    RegionIndex to = -1;
    int connector = -1;  ///< index into Home::connectors
    Point fromDoor;      ///< the stop's door on from's level
    Point toDoor;        ///< on to's level
    Real walk = 0;       ///< metres walked: rep(from) → fromDoor and toDoor → rep(to)
    Real seconds = 0;    ///< the expected wait and ride (SPEC §14)
    Real waitSeconds = 0;///< the expected wait in it (lifts; stairs 0)
    bool stairs = false;

    /// The edge's length for a resident walking at speed: its walk plus speed × its time (SPEC §14).
    Real metresAt(Real speed) const { return walk + speed * seconds; }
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
    /// Index of the region's level in Home::levels (0 on a one-level home).
    int level(RegionIndex r) const { return m_level[static_cast<size_t>(r)]; }
    int levelCount() const { return m_levelCount; }
    const std::string &levelId(int level) const { return m_levelIds[static_cast<size_t>(level)]; }
    /// The level's name, else its id.
    const std::string &levelName(int level) const { return m_levelNames[static_cast<size_t>(level)]; }
    const std::string &connectorId(int c) const { return m_connectorIds[static_cast<size_t>(c)]; }
    /// The connector's name, else its id.
    const std::string &connectorName(int c) const { return m_connectorNames[static_cast<size_t>(c)]; }
    bool isMultiLevel() const { return m_levelCount > 1 || !m_connectorEdges.empty(); }

    /// Regions sharing a doorway with r (closed doorways included: residents pass them),
    /// sorted by region id.
    const std::vector<RegionIndex> &neighbours(RegionIndex r) const
    {
        return m_neighbours[static_cast<size_t>(r)];
    }
    /// The drives the robot may take out of r (closed doorways excluded), sorted by target id:
    /// the order in which backward induction breaks ties between drives.
    const std::vector<DrivePath> &drives(RegionIndex r) const { return m_drives[static_cast<size_t>(r)]; }
    /// The drive k→l (the shortest, if lifts give several), or nullptr if l is not a robot
    /// neighbour of k. With connector ≥ 0: the ride on that lift.
    const DrivePath *drive(RegionIndex k, RegionIndex l, int connector = -2) const;
    /// Whether the robot may take the drive starting at t: a ride's lift is in service throughout.
    bool driveOpenAt(const DrivePath &drive, Seconds t) const;
    /// Whether some lift of the home has times out of service (none on a one-level home).
    bool hasOutOfService() const;
    /// Whether the lift is out of service at some time in [start, end).
    bool connectorOutOfService(int connector, Seconds start, Seconds end) const;
    /// The lifts and stairs leaving r, as residents use them.
    const std::vector<ConnectorEdge> &connectorEdges(RegionIndex r) const
    {
        return m_connectorEdges.empty() ? m_noEdges : m_connectorEdges[static_cast<size_t>(r)];
    }

    /// d(R1,R2) over the doorway graph with edge weights len(k,l), closed doors included
    /// (the motion model of Eq. 1–2), lifts and stairs at the default walking speed; infinity
    /// when unreachable, 0 on the diagonal.
    Real distance(RegionIndex a, RegionIndex b) const { return m_distance(a, b); }
    const Matrix &distances() const { return m_distance; }
    /// d(R1,R2) for a resident walking at speed who takes the stairs or not: lifts and stairs
    /// count as speed × their time (SPEC §14). Equals distances() on a home without connectors.
    Matrix walkingDistances(Real speed, bool stairs) const;
    /// Shortest robot-drive distance (closed doors excluded); infinity when unreachable.
    Real robotDistance(RegionIndex a, RegionIndex b) const { return m_robotDistance(a, b); }

    /// T^s_k = max(1, ⌈A_k · search_seconds_per_m2 / Δt⌉).
    int searchSteps(RegionIndex r) const { return m_searchSteps[static_cast<size_t>(r)]; }

    /// Whether the robot may enter, rest or search in r at time t (robot_allowed, robot_quiet).
    bool robotAllowedAt(RegionIndex r, Seconds t) const;

    /// The region of that level containing p (covered_by), or -1.
    RegionIndex regionAt(const Point &p, int level = 0) const;
    /// Whether the segment a–b lies inside that level's floor (the union of its regions) — line
    /// of sight, which never crosses levels.
    bool insideFloor(const Point &a, const Point &b, int level = 0) const;
    /// p itself if it lies in region r, else the closest point of r's boundary.
    Point nearestInside(RegionIndex r, const Point &p) const;
    /// Shortest path from a to b inside region r (both points in r); straight if visible.
    Polyline pathInside(RegionIndex r, const Point &a, const Point &b) const;

    /// Connected components of the doorway graph (closed doors included), one label per region.
    const std::vector<int> &components() const { return m_component; }

    /// The wall segments of a level: region edges with the doorway openings cut out (shared walls included).
    const std::vector<Segment> &walls(int level = 0) const;

private:
    struct Index; ///< point location, walls and in-region paths; immutable, so copies share it
    void buildDrives(const Home &home);
    void buildConnectors(const Home &home);
    void buildDistances();
    void buildComponents();
    bool insideSomeRegion(const Point &p, Real tolerance, int level) const;

    std::shared_ptr<const Index> m_index;
    std::unordered_map<std::string, RegionIndex> m_lookup;
    /// Per region: neighbour → shortest len over all its doorways (closed ones included).
    std::vector<std::unordered_map<RegionIndex, Real>> m_allLength;
    std::vector<std::string> m_ids;
    std::vector<Polygon> m_polygons;
    std::vector<Real> m_area;
    std::vector<Point> m_rep;
    std::vector<int> m_class;
    std::vector<int> m_level;
    int m_levelCount = 1;
    std::vector<std::string> m_levelIds, m_levelNames, m_connectorIds, m_connectorNames;
    std::vector<std::vector<ConnectorEdge>> m_connectorEdges; ///< per region; empty without connectors
    std::vector<ConnectorEdge> m_noEdges;
    std::vector<std::vector<TimeWindow>> m_outOfService;      ///< per connector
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
