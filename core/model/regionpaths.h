#pragma once
// Shortest paths inside one simple polygon: straight where visible, else through its reflex vertices.

#include "model/types.h"

#include <utility>
#include <vector>

namespace musb {

/// One region's polygon prepared for point-in-polygon, visibility and shortest-path queries.
class RegionPaths final
{
public:
    explicit RegionPaths(const Polygon &polygon);

    /// Whether p lies inside or on the boundary (within tolerance).
    bool covers(const Point &p, Real tolerance = 1e-9) const;
    /// p itself if covered, else the closest point of the boundary.
    Point nearestCovered(const Point &p) const;
    /// Whether the segment a–b lies inside the closed polygon (walking along an edge is inside).
    bool sees(const Point &a, const Point &b) const;
    /// The shortest path from a to b inside the polygon; a point outside first steps onto the
    /// nearest boundary point (doorway midpoints may lie up to 0.05 m off the boundary).
    Polyline shortestPath(const Point &a, const Point &b) const;

private:
    Polyline shortestCoveredPath(const Point &a, const Point &b) const;

    std::vector<Point> m_vertices;  ///< open, counter-clockwise
    std::vector<int> m_reflex;      ///< indices of the reflex vertices
    /// Visibility graph among the reflex vertices: (index into m_reflex, length).
    std::vector<std::vector<std::pair<int, Real>>> m_graph;
};

} // namespace musb
