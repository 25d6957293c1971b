#pragma once
// Small planar helpers shared by the floor model and validation (no Qt, plain doubles).

#include "model/types.h"

#include <cmath>
#include <vector>

namespace musb {

/// Tolerance, in metres, below which two geometric quantities count as equal.
constexpr Real kGeometryEpsilon = 1e-9;

/// ⌈x − ε⌉ and ⌊x + ε⌋ for counting steps: an exact multiple of Δt (or of v·Δt) must not gain or
/// lose a step to rounding.
inline int ceilSteps(Real x) { return static_cast<int>(std::ceil(x - kGeometryEpsilon)); }
inline int floorSteps(Real x) { return static_cast<int>(std::floor(x + kGeometryEpsilon)); }

inline Real cross(const Point &o, const Point &a, const Point &b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

inline Real distance(const Point &a, const Point &b)
{
    const Real dx = b.x() - a.x();
    const Real dy = b.y() - a.y();
    return std::sqrt(dx * dx + dy * dy);
}

/// Parameter t of the projection of p on the line a + t·(b − a); 0 for a degenerate segment.
Real projectionParameter(const Point &p, const Point &a, const Point &b);
Point lerp(const Point &a, const Point &b, Real t);
Point closestPointOnSegment(const Point &p, const Point &a, const Point &b);
Real distanceToSegment(const Point &p, const Point &a, const Point &b);
/// Signed distance of p from the line through a and b (positive on the left).
Real signedDistanceToLine(const Point &p, const Point &a, const Point &b);

/// Whether the open segments a–b and c–d cross at one interior point (touching does not count).
bool crossesProperly(const Point &a, const Point &b, const Point &c, const Point &d);

/// The ring's distinct vertices, open (last ≠ first), consecutive duplicates removed.
std::vector<Point> openVertices(const Ring &ring);
/// Whether the closed outline through the open vertices crosses or touches itself (spikes included).
bool selfIntersects(const std::vector<Point> &vertices);
/// Whether every coordinate of the ring is finite.
bool isFinite(const Ring &ring);

/// The bounding box of the points (min/max; Boost's envelope warns under -Wmaybe-uninitialized).
Box boundingBox(const std::vector<Point> &points);

Real length(const Polyline &line);
/// Appends p unless it repeats the last point.
void appendDistinct(Polyline &line, const Point &p);

} // namespace musb
