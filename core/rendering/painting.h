#pragma once
// Drawing helpers the painted views share — the document layer's renderers (plan, charts, plots)
// and the studio's scene items: one definition each instead of a copy per file.

#include "model/types.h"

#include <QColor>
#include <QFont>
#include <QPointF>

class QPainter;
class QPen;
class QString;

namespace musb {
enum class ActionKind; // planning/planner.h
}

namespace musb::doc {

/// The plan's colours: the exported plan (PlanRenderer) and the studio's preview (its path, its
/// legend, its timeline) paint with these, so that screen and exports read alike.
namespace palette {
inline constexpr QColor path(0x1f, 0x5f, 0xbf);   ///< the robot's path, its arrows and search badges
inline constexpr QColor start(0x1a, 0x9e, 0x3a);  ///< the ring around the start
inline constexpr QColor robot(0x10, 0x30, 0x70);  ///< the robot, and where the path ends
inline constexpr QColor drive(0x6c, 0x9b, 0xdc);  ///< a drive on the timeline
inline constexpr QColor search(0xf0, 0xa0, 0x30); ///< a search on the timeline
inline constexpr QColor rest(0xd4, 0xd4, 0xd4);   ///< a rest on the timeline
inline constexpr QColor now(0xcb, 0x18, 0x1d);    ///< the shown time's line across the timeline
/// A timeline step's colour: drive, search or rest.
QColor action(ActionKind kind);
} // namespace palette

/// A planner point as Qt's, in metres.
inline QPointF qtPoint(const Point &p)
{
    return QPointF(p.x(), p.y());
}

/// A font `pixels` high (rounded, at least 1), for text sized in scene pixels.
QFont pixelFont(qreal pixels, bool bold = false);

/// Text with a halo (halo's colour and width) under it, so that it stays legible over heatmaps,
/// paths and room colours.
void haloText(QPainter &p, const QPointF &baseline, const QString &text, const QFont &font, const QColor &colour,
              const QPen &halo);

} // namespace musb::doc
