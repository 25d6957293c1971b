#pragma once
// Regions' rings as Qt polygons, and the two planar measures the editing rules need.

#include "model/home.h"

#include <QLineF>
#include <QPolygonF>

namespace musb::doc {

/// The region's vertices without the closing repeat.
QPolygonF openRing(const musb::Region &region);
/// region with its ring replaced by vertices (closed again; orientation kept as given).
musb::Region withRing(musb::Region region, const QPolygonF &vertices);
/// The point of segment s nearest to p, and its parameter t ∈ [0, 1].
QPointF project(QPointF p, const QLineF &s, double *t = nullptr);
double distance(QPointF a, QPointF b);

} // namespace musb::doc
