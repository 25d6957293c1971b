#include "model/regionpaths.h"

#include "model/geometry.h"

#include <algorithm>
#include <limits>

namespace musb {

RegionPaths::RegionPaths(const Polygon &polygon)
    : m_vertices(openVertices(polygon.outer()))
{
    const size_t n = m_vertices.size();
    if (n < 3)
        return;
    for (size_t i = 0; i < n; ++i) {
        const Point &prev = m_vertices[(i + n - 1) % n];
        const Point &next = m_vertices[(i + 1) % n];
        // Counter-clockwise ring: a right turn marks a reflex vertex, the only places a
        // shortest path inside a simple polygon bends.
        if (signedDistanceToLine(next, prev, m_vertices[i]) < -kGeometryEpsilon)
            m_reflex.push_back(static_cast<int>(i));
    }
    m_graph.resize(m_reflex.size());
    for (size_t i = 0; i < m_reflex.size(); ++i)
        for (size_t j = i + 1; j < m_reflex.size(); ++j) {
            const Point &p = m_vertices[static_cast<size_t>(m_reflex[i])];
            const Point &q = m_vertices[static_cast<size_t>(m_reflex[j])];
            if (sees(p, q)) {
                m_graph[i].emplace_back(static_cast<int>(j), distance(p, q));
                m_graph[j].emplace_back(static_cast<int>(i), distance(p, q));
            }
        }
}

bool RegionPaths::covers(const Point &p, Real tolerance) const
{
    const size_t n = m_vertices.size();
    bool inside = false;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Point &a = m_vertices[i];
        const Point &b = m_vertices[j];
        if (distanceToSegment(p, a, b) <= tolerance)
            return true;
        if ((a.y() > p.y()) != (b.y() > p.y())
            && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

Point RegionPaths::nearestCovered(const Point &p) const
{
    if (m_vertices.empty() || covers(p))
        return p;
    Point best = m_vertices.front();
    Real bestDistance = std::numeric_limits<Real>::infinity();
    const size_t n = m_vertices.size();
    for (size_t i = 0; i < n; ++i) {
        const Point q = closestPointOnSegment(p, m_vertices[i], m_vertices[(i + 1) % n]);
        if (distance(p, q) < bestDistance) {
            bestDistance = distance(p, q);
            best = q;
        }
    }
    return best;
}

bool RegionPaths::sees(const Point &a, const Point &b) const
{
    const size_t n = m_vertices.size();
    if (n < 3)
        return false;
    if (distance(a, b) <= kGeometryEpsilon)
        return covers(a);
    // No edge may cross a–b; between the points where the boundary touches a–b the segment
    // is wholly inside or wholly outside, so one midpoint per piece decides.
    std::vector<Real> cuts{0, 1};
    for (size_t i = 0; i < n; ++i) {
        const Point &c = m_vertices[i];
        const Point &d = m_vertices[(i + 1) % n];
        if (crossesProperly(a, b, c, d))
            return false;
        if (distanceToSegment(c, a, b) <= kGeometryEpsilon)
            cuts.push_back(std::clamp(projectionParameter(c, a, b), Real(0), Real(1)));
    }
    std::sort(cuts.begin(), cuts.end());
    const Real minPiece = kGeometryEpsilon / distance(a, b);
    for (size_t i = 1; i < cuts.size(); ++i)
        if (cuts[i] - cuts[i - 1] > minPiece && !covers(lerp(a, b, 0.5 * (cuts[i - 1] + cuts[i]))))
            return false;
    return true;
}

Polyline RegionPaths::shortestPath(const Point &a, const Point &b) const
{
    const Point a2 = nearestCovered(a);
    const Point b2 = nearestCovered(b);
    Polyline path;
    appendDistinct(path, a);
    for (const Point &p : shortestCoveredPath(a2, b2))
        appendDistinct(path, p);
    appendDistinct(path, b);
    return path;
}

Polyline RegionPaths::shortestCoveredPath(const Point &a, const Point &b) const
{
    if (m_reflex.empty() || sees(a, b))
        return Polyline{a, b};
    // Dijkstra over the reflex vertices (0…k−1), a (k) and b (k+1); dense, as k is small.
    const size_t k = m_reflex.size();
    const auto vertex = [&](size_t i) { return m_vertices[static_cast<size_t>(m_reflex[i])]; };
    std::vector<Real> toB(k, -1);
    for (size_t i = 0; i < k; ++i)
        if (sees(vertex(i), b))
            toB[i] = distance(vertex(i), b);
    const Real inf = std::numeric_limits<Real>::infinity();
    std::vector<Real> dist(k + 2, inf);
    std::vector<int> previous(k + 2, -1);
    std::vector<bool> done(k + 2, false);
    for (size_t i = 0; i < k; ++i)
        if (sees(a, vertex(i))) {
            dist[i] = distance(a, vertex(i));
            previous[i] = static_cast<int>(k);
        }
    dist[k] = 0;
    done[k] = true;
    for (;;) {
        size_t u = k + 2;
        for (size_t i = 0; i < k + 2; ++i)
            if (!done[i] && dist[i] < inf && (u == k + 2 || dist[i] < dist[u]))
                u = i;
        if (u == k + 2 || u == k + 1)
            break;
        done[u] = true;
        const auto relax = [&](size_t v, Real w) {
            if (!done[v] && dist[u] + w < dist[v]) {
                dist[v] = dist[u] + w;
                previous[v] = static_cast<int>(u);
            }
        };
        for (const auto &[v, w] : m_graph[u])
            relax(static_cast<size_t>(v), w);
        if (toB[u] >= 0)
            relax(k + 1, toB[u]);
    }
    if (previous[k + 1] < 0)
        return Polyline{a, b}; // not reachable inside: only for points the caller did not validate
    std::vector<Point> reversed{b};
    for (int v = previous[k + 1]; v != static_cast<int>(k); v = previous[static_cast<size_t>(v)])
        reversed.push_back(vertex(static_cast<size_t>(v)));
    reversed.push_back(a);
    return Polyline(reversed.rbegin(), reversed.rend());
}

} // namespace musb
