#pragma once
// The preview drawn on the floor canvas: the heatmap as the region items' overlay fill, the
// trajectory item above it and the legend (a strip the window places under the canvas, off the
// floor), all following the scrubbed time.

#include "heatmap.h"

#include <QObject>
#include <QPointer>

class QGraphicsView;

namespace musb::ui {

class FloorScene;
class HeatLegend;
class PreviewController;
class TrajectoryItem;

/// Keeps the canvas in step with a PreviewController; the heatmap is recomputed only when the
/// snapshot, the mode, the resident or the plan step changes, so scrubbing redraws little.
class PreviewOverlay final : public QObject
{
    Q_OBJECT
public:
    PreviewOverlay(PreviewController *controller, FloorScene *scene, QGraphicsView *view, QObject *parent = nullptr);
    ~PreviewOverlay() override;

    HeatMode mode() const { return m_mode; }
    /// Index into the home's residents for the likelihood modes (-1: the first one queried).
    int resident() const { return m_resident; }
    bool isShown() const { return m_shown; }
    bool isSimulationShown() const { return !m_simulation.isEmpty(); }
    TrajectoryItem *trajectory() const { return m_trajectory; }
    /// Unparented until the window puts it in a layout (then the window owns it).
    HeatLegend *legend() const { return m_legend; }
    /// The values the regions are coloured by now (empty while nothing is shown).
    const HeatValues &heat() const { return m_heat; }

public slots:
    /// The canvas's zoom: the legend's scale bar and the path's pixel-sized marks follow it.
    void setPixelsPerMetre(double pixelsPerMetre);
    void setMode(musb::ui::HeatMode mode);
    void setResident(int resident);
    void setShown(bool shown);
    /// A simulated run is drawn on the floor (what: which one; empty: none): the plan's path and
    /// robot step aside so that one robot and one clock are shown, and the legend says so.
    void setSimulationShown(const QString &what);
    /// On several levels: as the scrubbed time moves (scrubbing, a click in the timeline,
    /// playback) the canvas shows the level the robot is on then. On by default.
    void setFollow(bool follow);
public:
    bool follows() const { return m_follow; }

private:
    void onSnapshot();
    void onTime();
    void refreshHeat(bool force);
    QString note() const;

    PreviewController *m_controller;
    QPointer<FloorScene> m_scene; ///< deletes the trajectory item if it goes first
    QPointer<QGraphicsView> m_view;
    TrajectoryItem *m_trajectory;
    HeatLegend *m_legend;
    HeatMode m_mode = HeatMode::Reward;
    int m_resident = -1;
    bool m_shown = true;
    QString m_simulation;
    bool m_follow = true;
    Seconds m_followedTime = -1;
    HeatValues m_heat;
    long long m_heatStep = -1; ///< the plan step the heat was evaluated for
};

} // namespace musb::ui
