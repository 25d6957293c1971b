#pragma once
// One renderer for plans (the paper's Fig. 1): the floor, the reward heatmap at one time, the
// trajectory and a timeline of the plan's sequences. Used by `musb plan --png/--svg/--pdf` and the
// studio's exports; QtGui/QtSvg only.

#include "model/floor.h"
#include "model/home.h"
#include "planning/planner.h"

#include <QColor>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QTransform>

#include <vector>

class QPainter;

namespace musb::doc {

enum class ImageFormat { Png, Svg, Pdf };

/// Paints a home's floor with a plan in a scene whose width is fixed and height follows the floor.
class PlanRenderer final
{
public:
    /// The scene's width in its own units; sceneSize() scales with it, text included.
    static constexpr qreal kSceneWidth = 1600;

    /// home and floor must outlive the renderer (or the next setHome()).
    void setHome(const Home &home, const Floor &floor);
    /// plan may be null (floor only); it must outlive the renderer or the next setPlan().
    void setPlan(const Plan *plan);
    /// The time of the heatmap (clamped to the plan's window); default the plan's start.
    void setTime(Seconds t);
    /// Overrides the title line (default: the query).
    void setTitle(const QString &title);
    /// What the rooms are coloured by when it is not the search reward (the studio's heatmap
    /// modes: a likelihood, a component, availability): a value per region index, and the
    /// legend's title and unit. Empty values: the reward again.
    struct HeatLayer
    {
        std::vector<Real> values;
        QString title;
        QString unit;
    };
    void setHeatLayer(HeatLayer layer);
    /// Which level of a building to draw (index into Home::levels); −1, the default: every level,
    /// side by side, bottom floor first (SPEC §14). A one-level home has only level 0.
    void setLevel(int level);
    /// A line per level drawn after its name (the studio's overview: the chance that the sought
    /// residents are on it); empty or missing entries draw nothing.
    void setLevelNotes(std::vector<QString> notes) { m_levelNotes = std::move(notes); }
    int level() const { return m_level; }
    int levelCount() const { return m_floor ? m_floor->levelCount() : 1; }

    QSizeF sceneSize() const;
    /// Where the floor (every level drawn, with its name) lies in the scene: what an overview
    /// crops to when the title, legend and timeline are shown elsewhere.
    QRectF floorArea() const;
    /// Paints the whole scene scaled into target (aspect kept, centred).
    void paint(QPainter &painter, const QRectF &target) const;

    /// Maps a world point (metres, y up) to where paint(…, target) draws it.
    QTransform worldTransform(const QRectF &target) const;
    /// The heatmap's value per region at the current time: r(R,t)/A(R) (empty without a plan).
    std::vector<Real> heat() const;
    /// The heatmap colour of a value v in [0, max] (white → red, Fig. 1).
    static QColor heatColour(Real v, Real max);

private:
    struct Layout;
    Layout layout() const;
    int step() const;
    /// The time set, within the plan's window: what the title and the timeline's mark show.
    Seconds shownTime() const;
    QString title(bool idsOnly = false) const;
    void paintFloor(QPainter &p, const Layout &l) const;
    void paintLabels(QPainter &p, const Layout &l) const;
    void paintMarkers(QPainter &p, const Layout &l) const;
    void paintTrajectory(QPainter &p, const Layout &l) const;
    void paintLegend(QPainter &p, const Layout &l) const;
    void paintLegendEntries(QPainter &p, const Layout &l, qreal y) const; ///< the path's symbols, from y down
    void paintTimeline(QPainter &p, const Layout &l) const;
    /// The planned path in scene points: one piece per level it passes (a ride starts a new one).
    std::vector<std::vector<QPointF>> trajectory(const Layout &l) const;
    bool shows(RegionIndex r) const;
    static void paintPath(QPainter &p, const std::vector<QPointF> &points);

    const Home *m_home = nullptr;
    const Floor *m_floor = nullptr;
    const Plan *m_plan = nullptr;
    std::optional<Seconds> m_time;
    QString m_title;
    HeatLayer m_layer;
    int m_level = -1;
    std::vector<QString> m_levelNotes;
};

/// Renders to a file: PNG (kSceneWidth pixels wide, antialiased), SVG or PDF. False and *error on
/// failure. A PDF of a building drawn whole has a page per level.
bool writePlanImage(const PlanRenderer &renderer, const QString &path, ImageFormat format,
                    QString *error = nullptr);

} // namespace musb::doc
