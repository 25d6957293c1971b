#pragma once
// Snapping of the cursor to the grid, to vertices and to edges of the floor's regions.

#include <QObject>
#include <QPointF>
#include <QString>
#include <vector>

namespace musb {
struct Home;
}

namespace musb::ui {

/// Where a point snapped to, and why.
struct SnapResult final
{
    enum class Kind { None, Grid, Vertex, Edge };
    QPointF point;
    Kind kind = Kind::None;
};

/// The snapping state the toolbar toggles; Ctrl (without Shift) inverts it while held.
class Snapper final : public QObject
{
    Q_OBJECT
public:
    explicit Snapper(QObject *parent = nullptr);

    bool isEnabled() const { return m_enabled; }
    bool gridEnabled() const { return m_grid; }
    bool vertexEnabled() const { return m_vertex; }
    bool edgeEnabled() const { return m_edge; }
    double gridSize() const { return m_gridSize; }

    void setEnabled(bool on);
    void setGridEnabled(bool on);
    void setVertexEnabled(bool on);
    void setEdgeEnabled(bool on);
    void setGridSize(double metres);
    /// The level whose corners and walls one snaps to (SPEC §14: the level being drawn).
    void setLevel(int level) { m_level = level; }
    int level() const { return m_level; }

    /// Whether snapping applies for these modifiers (Ctrl alone inverts; Ctrl+Shift is the
    /// vertex tool's detach and leaves snapping as it is).
    bool activeFor(Qt::KeyboardModifiers modifiers) const;

    /// Snaps p (map coordinates) for a view of pixelsPerMetre: a vertex within the tolerance
    /// first, then an edge, then the grid. Points in ignore (moving vertices) and edges touching
    /// them are skipped.
    SnapResult snap(const musb::Home &home, QPointF p, double pixelsPerMetre,
                    Qt::KeyboardModifiers modifiers, const std::vector<QPointF> &ignore = {}) const;

    /// "grid 0.5 m, vertices, edges" or "off", for the status bar.
    QString describe() const;

signals:
    void changed();

private:
    bool m_enabled = true;
    bool m_grid = true;
    bool m_vertex = true;
    bool m_edge = true;
    double m_gridSize = 0.5;
    int m_level = 0;
    double m_tolerance = 10;
};

} // namespace musb::ui
