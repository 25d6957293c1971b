#pragma once
// The floor-editing rules as verbs on the document (Tiled's MapDocument methods): shared vertices
// move together, doorway ends follow their wall, a vertex inserted into a shared wall goes into
// both rooms, and no room keeps fewer than three corners.

#include "model/home.h"

#include <QPointF>
#include <QString>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace musb::doc {

class EditorDocument;

using VertexRef = std::pair<int, int>; ///< (region index, vertex index in the open ring)
using VertexSet = std::set<VertexRef>;

/// Vertices this close (metres) are one shared vertex of neighbouring rooms.
inline constexpr double kSameVertex = 1e-6;

/// A move of some vertices, remembered as the floor was when it began, so that every step of a
/// drag is computed from the start and the steps merge into one undo step.
class VertexMove final
{
public:
    /// Every vertex that moves (the shared ones included unless the move was detached).
    const VertexSet &vertices() const { return m_vertices; }
    /// Where they were at the start.
    const std::vector<QPointF> &startPoints() const { return m_points; }
    bool isEmpty() const { return m_vertices.empty(); }

private:
    friend class FloorVerbs;
    VertexSet m_vertices;
    std::vector<QPointF> m_points;
    std::map<int, musb::Region> m_regions;   ///< the regions touched, as they were
    std::map<int, musb::Doorway> m_doorways; ///< the doorways of those regions, as they were
};

/// What removeVertices() did.
struct VertexRemoval final
{
    bool removed = false;
    std::string tooFewCorners; ///< the region that would keep fewer than three corners (refused)
};

/// The floor-editing verbs. Each pushes one QUndoCommand on the document's stack (a drag's steps
/// merge), so the vertex tool, the properties panel and the tests all edit by the same rules.
class FloorVerbs final
{
public:
    explicit FloorVerbs(EditorDocument *document);

    /// The vertices plus every vertex coincident with one of them.
    VertexSet withShared(const VertexSet &vertices) const;
    /// Begins moving vertices; detach: only these, not the coincident corners of neighbours.
    VertexMove beginMove(const VertexSet &vertices, bool detach = false) const;
    /// The move's vertices at their start + delta, doorway ends following (MoveVertices).
    /// Steps with the same mergeKey ≥ 0 merge into one undo step; a step back to the start
    /// leaves no step behind.
    void moveBy(const VertexMove &move, QPointF delta, int mergeKey = -1) const;
    /// A vertex (and, unless detached, the vertices shared with it) to p: one undo step, as a
    /// drag of the same vertex ends. False for an unknown vertex or no change.
    bool moveVertex(VertexRef vertex, QPointF p, bool detach = false) const;

    /// Inserts a vertex at the point of the edge nearest to p (within tolerance metres), and
    /// into every other region with an edge through that point (a shared wall). Returns the new
    /// vertex of the nearest edge's region. level ≥ 0: only that level's rooms (walls are shared
    /// within a level).
    std::optional<VertexRef> insertVertexNear(QPointF p, double tolerance, int level = -1) const;
    /// Inserts a vertex at `at` into region's edge from vertex `edge` to the next, and into the
    /// other regions' edges through `at` (the neighbour's side of a shared wall).
    std::optional<VertexRef> insertVertex(int region, int edge, QPointF at) const;
    /// Removes the vertices (and, unless detached, the vertices shared with them); refused, with
    /// nothing changed, if a region would keep fewer than three corners. Doorway ends left off
    /// the new walls move to the nearest point of their room's boundary.
    VertexRemoval removeVertices(const VertexSet &vertices, bool detach = false) const;

private:
    QPointF vertexAt(const VertexRef &vertex) const;

    EditorDocument *m_doc;
};

} // namespace musb::doc
