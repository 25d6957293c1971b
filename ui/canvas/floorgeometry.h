#pragma once
// Small planar helpers the tools share: rings as QPolygonF, projections, shared walls.

#include "canvas/shownlevel.h"
#include "editing/floorrings.h"
#include "model/home.h"

#include <QLineF>
#include <QPolygonF>

#include <optional>

namespace musb::ui {

using doc::distance;
using doc::openRing;
using doc::project;
using doc::withRing;

/// A new region's ring: closed and made counter-clockwise (SPEC §3 normalises on load).
musb::Polygon normalisedPolygon(const QPolygonF &vertices);
double polygonArea(const musb::Region &region);

/// A piece of wall two regions share (collinear, overlapping edges), where a doorway can go.
struct SharedWall final
{
    int a = -1;
    int b = -1;
    QLineF segment;
};

/// The shared wall nearest to p within tolerance metres, between two rooms of that level.
std::optional<SharedWall> sharedWallNear(const musb::Home &home, int level, QPointF p, double tolerance);
/// The shared wall of regions a and b that passes within tolerance of p (for doorway ends).
std::optional<SharedWall> sharedWallOf(const musb::Home &home, int a, int b, QPointF p, double tolerance);

} // namespace musb::ui
