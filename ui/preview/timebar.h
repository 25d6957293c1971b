#pragma once
// The preview's time controls under the canvas: play/pause, playback speed, a slider from the
// start to the deadline, the time, and the plan's timeline strip.

#include "previewsnapshot.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace musb::ui {

class PlanTimeline;
class PreviewController;

/// Binds a slider and a timeline strip to PreviewController::time(); playback advances it.
class TimeBar final : public QWidget
{
    Q_OBJECT
public:
    explicit TimeBar(PreviewController *controller, QWidget *parent = nullptr);

    QSlider *slider() const { return m_slider; }
    PlanTimeline *timeline() const { return m_timeline; }
    bool isPlaying() const { return m_playing; }
    /// Simulated seconds per real second.
    double speed() const;

public slots:
    void setPlaying(bool playing);
    void togglePlaying() { setPlaying(!m_playing); }

private:
    void syncRange();
    void showTime(Seconds t);
    void tick();

    PreviewController *m_controller;
    QToolButton *m_play;
    QSlider *m_slider;
    QLabel *m_label;
    QComboBox *m_speed;
    PlanTimeline *m_timeline;
    QTimer m_timer;
    QElapsedTimer m_wall;
    bool m_playing = false;
};

} // namespace musb::ui
