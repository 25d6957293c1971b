#include "rendering/painting.h"

#include "planning/planner.h"

#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QString>

#include <algorithm>
#include <cmath>

namespace musb::doc {

QColor palette::action(ActionKind kind)
{
    return kind == ActionKind::Drive ? drive : kind == ActionKind::Search ? search : rest;
}

QFont pixelFont(qreal pixels, bool bold)
{
    QFont f;
    f.setPixelSize(std::max(1, int(std::lround(pixels))));
    f.setBold(bold);
    return f;
}

void haloText(QPainter &p, const QPointF &baseline, const QString &text, const QFont &font, const QColor &colour,
              const QPen &halo)
{
    QPainterPath path;
    path.addText(baseline, font, text);
    p.strokePath(path, halo);
    p.fillPath(path, colour);
}

} // namespace musb::doc
