#include "snapper.h"
#include "localeformat.h"

#include "shownlevel.h"

#include "model/home.h"

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb::ui {

Snapper::Snapper(QObject *parent)
    : QObject(parent)
{}

void Snapper::setEnabled(bool on) { m_enabled = on; emit changed(); }
void Snapper::setGridEnabled(bool on) { m_grid = on; emit changed(); }
void Snapper::setVertexEnabled(bool on) { m_vertex = on; emit changed(); }
void Snapper::setEdgeEnabled(bool on) { m_edge = on; emit changed(); }

void Snapper::setGridSize(double metres)
{
    if (metres > 0)
        m_gridSize = metres;
    emit changed();
}

bool Snapper::activeFor(Qt::KeyboardModifiers modifiers) const
{
    const bool invert = (modifiers & Qt::ControlModifier) && !(modifiers & Qt::ShiftModifier);
    return m_enabled != invert;
}

namespace {

bool ignored(const musb::Point &p, const std::vector<QPointF> &ignore)
{
    for (const QPointF &q : ignore)
        if (std::abs(q.x() - p.x()) < 1e-9 && std::abs(q.y() - p.y()) < 1e-9)
            return true;
    return false;
}

QPointF closestOnSegment(QPointF p, QPointF a, QPointF b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    if (len2 <= 0)
        return a;
    const double t = std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0);
    return a + t * ab;
}

double distance(QPointF a, QPointF b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

} // namespace

SnapResult Snapper::snap(const musb::Home &home, QPointF p, double pixelsPerMetre,
                         Qt::KeyboardModifiers modifiers, const std::vector<QPointF> &ignore) const
{
    if (!activeFor(modifiers))
        return {p, SnapResult::Kind::None};
    const double tol = m_tolerance / std::max(pixelsPerMetre, 1e-9);
    double bestVertex = tol, bestEdge = tol;
    SnapResult vertex{p, SnapResult::Kind::None}, edge{p, SnapResult::Kind::None};
    for (const musb::Region &region : home.regions) {
        if (!shownLevel(home, region.level, m_level))
            continue; // another level's corners are not on this drawing
        const auto &ring = region.polygon.outer();
        for (size_t i = 0; i + 1 < ring.size(); ++i) {
            const QPointF a(ring[i].x(), ring[i].y());
            const QPointF b(ring[i + 1].x(), ring[i + 1].y());
            const bool skipA = ignored(ring[i], ignore);
            if (m_vertex && !skipA && distance(a, p) < bestVertex) {
                bestVertex = distance(a, p);
                vertex = {a, SnapResult::Kind::Vertex};
            }
            if (m_edge && !skipA && !ignored(ring[i + 1], ignore)) {
                const QPointF c = closestOnSegment(p, a, b);
                if (distance(c, p) < bestEdge) {
                    bestEdge = distance(c, p);
                    edge = {c, SnapResult::Kind::Edge};
                }
            }
        }
    }
    if (vertex.kind != SnapResult::Kind::None)
        return vertex;
    if (edge.kind != SnapResult::Kind::None)
        return edge;
    if (m_grid)
        return {QPointF(std::round(p.x() / m_gridSize) * m_gridSize,
                        std::round(p.y() / m_gridSize) * m_gridSize),
                SnapResult::Kind::Grid};
    return {p, SnapResult::Kind::None};
}

QString Snapper::describe() const
{
    if (!m_enabled)
        return tr("off");
    QStringList parts;
    if (m_grid)
        parts << tr("grid %1 m").arg(localeformat::number(m_gridSize));
    if (m_vertex)
        parts << tr("vertices");
    if (m_edge)
        parts << tr("edges");
    return parts.isEmpty() ? tr("off") : parts.join(QStringLiteral(", "));
}

} // namespace musb::ui
