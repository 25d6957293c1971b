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

namespace musb::doc {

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
