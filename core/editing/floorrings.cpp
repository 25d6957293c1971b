#include "editing/floorrings.h"

#include <algorithm>
#include <cmath>

namespace musb::doc {

QPolygonF openRing(const musb::Region &region)
{
    QPolygonF out;
    const auto &ring = region.polygon.outer();
    for (size_t i = 0; i + 1 < ring.size(); ++i)
        out << QPointF(ring[i].x(), ring[i].y());
    return out;
}

musb::Region withRing(musb::Region region, const QPolygonF &vertices)
{
    auto &ring = region.polygon.outer();
    ring.clear();
    for (QPointF p : vertices)
        ring.emplace_back(p.x(), p.y());
    if (!vertices.isEmpty())
        ring.emplace_back(vertices.front().x(), vertices.front().y());
    return region;
}

double distance(QPointF a, QPointF b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

QPointF project(QPointF p, const QLineF &s, double *t)
{
    const QPointF d = s.p2() - s.p1();
    const double len2 = QPointF::dotProduct(d, d);
    const double u = len2 > 0 ? std::clamp(QPointF::dotProduct(p - s.p1(), d) / len2, 0.0, 1.0) : 0;
    if (t)
        *t = u;
    return s.p1() + u * d;
}

} // namespace musb::doc
