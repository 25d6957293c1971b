#include "timebar.h"

#include "localeformat.h"

#include "plantimeline.h"
#include "previewcontroller.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <cmath>

namespace musb::ui {

TimeBar::TimeBar(PreviewController *controller, QWidget *parent)
    : QWidget(parent)
    , m_controller(controller)
    , m_play(new QToolButton)
    , m_slider(new QSlider(Qt::Horizontal))
    , m_label(new QLabel)
    , m_speed(new QComboBox)
    , m_timeline(new PlanTimeline)
{
    setObjectName(QStringLiteral("PreviewTimeBar"));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play the plan (Space in the time bar)"));
    m_play->setAutoRaise(true);
    m_slider->setObjectName(QStringLiteral("PreviewTimeSlider"));
    m_slider->setToolTip(tr("The time shown on the floor: heatmap and robot position"));
    m_label->setMinimumWidth(m_label->fontMetrics().horizontalAdvance(QStringLiteral(" 00:00:00 / 00:00 ")));
    for (int s : {1, 10, 30, 60, 120, 300})
        m_speed->addItem(tr("×%1").arg(s), s);
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Playback speed: simulated seconds per second"));

    auto *row = new QHBoxLayout;
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(m_play);
    row->addWidget(m_slider, 1);
    row->addWidget(m_label);
    row->addWidget(m_speed);
    auto *column = new QVBoxLayout(this);
    column->setContentsMargins(6, 2, 6, 2);
    column->setSpacing(2);
    column->addLayout(row);
    column->addWidget(m_timeline);

    m_timer.setInterval(16); // 60 fps
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &TimeBar::tick);
    connect(m_play, &QToolButton::clicked, this, &TimeBar::togglePlaying);
    connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
        m_controller->setTime(m_controller->query().start + v);
    });
    connect(m_timeline, &PlanTimeline::timeRequested, m_controller, &PreviewController::setTime);
    connect(m_controller, &PreviewController::timeChanged, this, &TimeBar::showTime);
    connect(m_controller, &PreviewController::queryChanged, this, &TimeBar::syncRange);
    connect(m_controller, &PreviewController::snapshotChanged, m_timeline, &PlanTimeline::setSnapshot);
    syncRange();
}

double TimeBar::speed() const { return m_speed->currentData().toDouble(); }

void TimeBar::syncRange()
{
    const Query &q = m_controller->query();
    const QSignalBlocker block(m_slider);
    m_slider->setRange(0, int(std::max(0.0, q.deadline - q.start)));
    m_slider->setPageStep(60);
    m_slider->setSingleStep(10);
    showTime(m_controller->time());
}

void TimeBar::showTime(Seconds t)
{
    const Query &q = m_controller->query();
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(int(std::lround(t - q.start)));
    }
    m_label->setText(QStringLiteral(" %1 / %2 ")
                         .arg(localeformat::timeOfDay(t, localeformat::Precision::Seconds), localeformat::timeOfDay(q.deadline)));
    m_timeline->setTime(t);
    if (m_playing && t >= q.deadline)
        setPlaying(false);
}

void TimeBar::setPlaying(bool playing)
{
    if (playing == m_playing)
        return;
    m_playing = playing;
    if (playing) {
        const Query &q = m_controller->query();
        if (m_controller->time() >= q.deadline) // play again from the start
            m_controller->setTime(q.start);
        m_wall.start();
        m_timer.start();
    } else {
        m_timer.stop();
    }
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TimeBar::tick()
{
    const double elapsed = static_cast<double>(m_wall.nsecsElapsed()) / 1e9;
    m_wall.start();
    m_controller->setTime(m_controller->time() + elapsed * speed());
}

} // namespace musb::ui
