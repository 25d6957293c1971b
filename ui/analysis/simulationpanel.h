#pragma once
// Runs the previewed query in the simulator with a chosen strategy and seed, on a worker thread,
// then plays the run back on the floor canvas: a time slider, play/pause and the run's events.

#include "preview/previewsnapshot.h"
#include "simulationoverlayitem.h"
#include "simulationrun.h"

#include <QPointer>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QThread;
class QTimer;
class QToolButton;

namespace musb::ui {

class FloorScene;

/// The Simulation dock: strategy, seed, Run, and the playback of the newest run.
class SimulationPanel final : public QWidget
{
    Q_OBJECT
public:
    /// Adds its overlay to scene (the scene owns it).
    explicit SimulationPanel(FloorScene *scene, QWidget *parent = nullptr);
    ~SimulationPanel() override;

    QComboBox *strategyBox() const { return m_strategy; }
    QSpinBox *seedBox() const { return m_seed; }
    QPushButton *runButton() const { return m_run; }
    QSlider *slider() const { return m_slider; }
    QToolButton *playButton() const { return m_play; }
    SimulationOverlayItem *overlay() const { return m_overlay; }
    /// The run shown (null before the first).
    std::shared_ptr<const SimulationRun> currentRun() const { return m_current; }
    bool isRunning() const { return m_thread != nullptr; }
    bool isPlaying() const;
    /// Simulated seconds per real second while playing.
    double playbackSpeed() const;

public slots:
    void setSnapshot(const musb::ui::SnapshotPtr &snapshot);
    /// Moves the playback to t (clamped to the run).
    void setTime(musb::Seconds t);
    /// Runs the current snapshot's query with the chosen strategy and seed in the background.
    void runSimulation();
    /// Playing shows the run on the floor again after stepAside().
    void setPlaying(bool playing);
    /// Takes the run off the floor (and stops it): a live robot is there now, and two robots
    /// on one floor would mislead. The run stays in the panel.
    void stepAside();

signals:
    void simulationFinished();
    void playbackTimeChanged(musb::Seconds t);

private:
    void finished(std::shared_ptr<const SimulationRun> run, const QString &error);
    void showRun(std::shared_ptr<const SimulationRun> run);
    void fillEvents();
    void advance();
    void sliderMoved(int value);
    void updateTimeLabel();
    void updateRunButton();

    QPointer<FloorScene> m_scene;
    QPointer<SimulationOverlayItem> m_overlay;
    SnapshotPtr m_snapshot;
    std::shared_ptr<const SimulationRun> m_current;
    QThread *m_thread = nullptr;

    QComboBox *m_strategy;
    QSpinBox *m_seed;
    QPushButton *m_run;
    QLabel *m_summary;
    QSlider *m_slider;
    QToolButton *m_play;
    QComboBox *m_speed;
    QLabel *m_timeLabel;
    QListWidget *m_events;
    QTimer *m_timer;
};

} // namespace musb::ui
