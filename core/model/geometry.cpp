#include "model/geometry.h"

#include <algorithm>
#include <cmath>

namespace musb {

Real projectionParameter(const Point &p, const Point &a, const Point &b)
{
    const Real dx = b.x() - a.x();
    const Real dy = b.y() - a.y();
    const Real len2 = dx * dx + dy * dy;
    if (len2 <= 0)
        return 0;
    return ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2;
}

Point lerp(const Point &a, const Point &b, Real t)
{
    return Point(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
}

Point closestPointOnSegment(const Point &p, const Point &a, const Point &b)
{
    return lerp(a, b, std::clamp(projectionParameter(p, a, b), Real(0), Real(1)));
}

Real distanceToSegment(const Point &p, const Point &a, const Point &b)
{
    return distance(p, closestPointOnSegment(p, a, b));
}

Real signedDistanceToLine(const Point &p, const Point &a, const Point &b)
{
    const Real len = distance(a, b);
    if (len <= 0)
        return distance(p, a);
    return cross(a, b, p) / len;
}

bool crossesProperly(const Point &a, const Point &b, const Point &c, const Point &d)
{
    // Strict sides with a tolerance: a point within ε of the other line touches, it does not cross.
    const auto side = [](Real s) { return s > kGeometryEpsilon ? 1 : (s < -kGeometryEpsilon ? -1 : 0); };
    const int sc = side(signedDistanceToLine(c, a, b));
    const int sd = side(signedDistanceToLine(d, a, b));
    if (sc * sd >= 0)
        return false;
    const int sa = side(signedDistanceToLine(a, c, d));
    const int sb = side(signedDistanceToLine(b, c, d));
    return sa * sb < 0;
}

std::vector<Point> openVertices(const Ring &ring)
{
    std::vector<Point> points;
    for (const Point &p : ring)
        if (points.empty() || distance(points.back(), p) > kGeometryEpsilon)
            points.push_back(p);
    while (points.size() > 1 && distance(points.front(), points.back()) <= kGeometryEpsilon)
        points.pop_back();
    return points;
}

bool selfIntersects(const std::vector<Point> &v)
{
    const size_t n = v.size();
    const auto edge = [&](size_t i) { return std::pair<const Point &, const Point &>(v[i], v[(i + 1) % n]); };
    for (size_t i = 0; i < n; ++i) {
        const auto [a, b] = edge(i);
        // A spike: the next edge folds straight back along this one.
        const Point &c = v[(i + 2) % n];
        if (std::abs(signedDistanceToLine(c, a, b)) <= kGeometryEpsilon
            && (c.x() - b.x()) * (b.x() - a.x()) + (c.y() - b.y()) * (b.y() - a.y()) < 0)
            return true;
        for (size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1)
                continue; // adjacent through the closing vertex
            const auto [p, q] = edge(j);
            if (std::max(p.x(), q.x()) < std::min(a.x(), b.x()) - kGeometryEpsilon
                || std::min(p.x(), q.x()) > std::max(a.x(), b.x()) + kGeometryEpsilon
                || std::max(p.y(), q.y()) < std::min(a.y(), b.y()) - kGeometryEpsilon
                || std::min(p.y(), q.y()) > std::max(a.y(), b.y()) + kGeometryEpsilon)
                continue;
            if (crossesProperly(a, b, p, q) || distanceToSegment(p, a, b) <= kGeometryEpsilon
                || distanceToSegment(q, a, b) <= kGeometryEpsilon || distanceToSegment(a, p, q) <= kGeometryEpsilon
                || distanceToSegment(b, p, q) <= kGeometryEpsilon)
                return true;
        }
    }
    return false;
}

bool isFinite(const Ring &ring)
{
    return std::all_of(ring.begin(), ring.end(),
                       [](const Point &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); });
}

Box boundingBox(const std::vector<Point> &points)
{
    Box box(Point(0, 0), Point(0, 0));
    if (points.empty())
        return box;
    box = Box(points.front(), points.front());
    for (const Point &p : points) {
        box.min_corner() = Point(std::min(box.min_corner().x(), p.x()), std::min(box.min_corner().y(), p.y()));
        box.max_corner() = Point(std::max(box.max_corner().x(), p.x()), std::max(box.max_corner().y(), p.y()));
    }
    return box;
}

Real length(const Polyline &line)
{
    Real sum = 0;
    for (size_t i = 1; i < line.size(); ++i)
        sum += distance(line[i - 1], line[i]);
    return sum;
}

void appendDistinct(Polyline &line, const Point &p)
{
    if (line.empty() || distance(line.back(), p) > kGeometryEpsilon)
        line.push_back(p);
}

} // namespace musb
