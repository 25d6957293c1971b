#pragma once
// Movement along a polyline whose segments each lie inside one region, for simulated residents and
// the simulated robot.

#include "model/types.h"

#include <vector>

namespace musb {

/// A path through the floor: points, and the region each segment lies in. Across levels a route
/// also has timed segments (SPEC §14): a wait at a lift's door, then the ride or the stairs, each
/// as long as the metres the mover covers in that time, so that every mover keeps its own pace.
struct Route final
{
    std::vector<Point> points;
    std::vector<RegionIndex> segmentRegion; ///< size points.size() − 1
    std::vector<Real> segmentLength;        ///< metres; a timed segment's are pace × its time
    std::vector<unsigned char> segmentTransit; ///< 1: in a lift cabin or on the stairs, seen by nobody
    RegionIndex startRegion = -1;           ///< the region of the first point

    /// Appends a polyline lying inside region r (its first point may repeat the last one).
    void append(const Polyline &leg, RegionIndex r);
    void append(const Point &p, RegionIndex r);
    /// Appends a timed segment to p (which may be where the route stands, or a door on another
    /// level) of `metres`, in region r; transit: in a cabin or on the stairs.
    void appendTimed(const Point &p, RegionIndex r, Real metres, bool transit);
    Real length() const;
};

/// Walks a Route at a given pace; stops at every vertex where the region changes so that the caller
/// can refuse or count the entry.
class PathFollower final
{
public:
    PathFollower() = default;
    explicit PathFollower(Route route);

    bool done() const;
    const Point &position() const { return m_position; }
    /// The region the mover is in: that of the segment it is on, or before a crossing the one it left.
    RegionIndex region() const { return m_region; }
    /// Whether the mover stands at a vertex where the next segment lies in another region.
    bool atCrossing() const;
    /// Whether the mover is in a lift cabin or on the stairs (SPEC §14: seen by nobody).
    bool inTransit() const;
    /// The region beyond the crossing (valid when atCrossing()).
    RegionIndex regionAhead() const;
    /// Steps over the crossing: region() becomes regionAhead().
    void cross();
    /// Moves up to distance metres, stopping at the end or at a crossing; returns the metres moved.
    Real advance(Real distance);
    /// The vertices passed by the last advance() calls are appended here, if set.
    void setTrail(std::vector<Point> *trail) { m_trail = trail; }
    const Route &route() const { return m_route; }

private:
    Route m_route;
    size_t m_segment = 0; ///< index of the segment being walked (== segmentRegion.size() when done)
    Real m_offset = 0;    ///< metres walked along that segment
    Point m_position;
    RegionIndex m_region = -1;
    std::vector<Point> *m_trail = nullptr;
};

} // namespace musb
