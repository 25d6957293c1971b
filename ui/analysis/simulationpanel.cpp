#include "simulationpanel.h"
#include "localeformat.h"
#include "document/issuetranslation.h"

#include "canvas/floorscene.h"
#include "document/qtstring.h"
#include "model/error.h"
#include "model/floor.h"
#include "planning/plannerregistry.h"
#include "simulationoverlayitem.h"
#include "workerthread.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QThread>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace musb::ui {

namespace {

constexpr int kTimerMs = 40;

QString clock(Seconds t)
{
    const int s = int(std::lround(t));
    return QStringLiteral("%1:%2:%3")
        .arg(s / 3600, 2, 10, QLatin1Char('0'))
        .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString residentName(const Home &home, int r)
{
    const Resident &res = home.residents[size_t(r)];
    return QString::fromStdString(res.name.empty() ? res.id : res.name);
}

QString regionName(const Home &home, RegionIndex r)
{
    const Region &region = home.regions[size_t(r)];
    return QString::fromStdString(region.name.empty() ? region.id : region.name);
}

} // namespace

SimulationPanel::SimulationPanel(FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_strategy(new QComboBox(this))
    , m_seed(new QSpinBox(this))
    , m_run(new QPushButton(tr("&Run"), this))
    , m_summary(new QLabel(this))
    , m_slider(new QSlider(Qt::Horizontal, this))
    , m_play(new QToolButton(this))
    , m_speed(new QComboBox(this))
    , m_timeLabel(new QLabel(this))
    , m_events(new QListWidget(this))
    , m_timer(new QTimer(this))
{
    for (const PlannerInfo &p : planners::all())
        m_strategy->addItem(qs(p.name), qs(p.name));
    m_strategy->setCurrentIndex(m_strategy->findData(qs(planners::defaultPlanner().name))); // SPEC §13
    m_strategy->setToolTip(tr("musb-belief: this project's planner (a belief over the rooms, corrected by where the "
                              "robot looked); musb: the planner as the paper has it; musb-memory: the paper's with a "
                              "memory of where it looked; wiw: Weighted Informed Walk; random: Random Walk; oracle: "
                              "sees where everyone truly is — the limit, in simulation only"));
    m_seed->setObjectName(QStringLiteral("SimulationSeed"));
    m_seed->setRange(0, 1'000'000'000);
    m_seed->setValue(1);
    m_seed->setToolTip(tr("The same seed gives the same run (as musb simulate --seed)"));
    for (int speed : {10, 30, 60, 120, 300})
        m_speed->addItem(tr("%1×").arg(speed), speed);
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Simulated seconds per second of playback"));
    m_play->setCheckable(true);
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setToolTip(tr("Play / pause (Space)"));
    m_play->setShortcut(Qt::Key_Space);
    m_summary->setWordWrap(true);
    m_timeLabel->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("00:00:00 ")));
    m_timer->setInterval(kTimerMs);

    auto *form = new QFormLayout;
    form->addRow(tr("&Strategy:"), m_strategy);
    form->addRow(tr("S&eed:"), m_seed);
    auto *playback = new QHBoxLayout;
    playback->addWidget(m_play);
    playback->addWidget(m_slider, 1);
    playback->addWidget(m_timeLabel);
    playback->addWidget(m_speed);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_run);
    layout->addWidget(m_summary);
    layout->addLayout(playback);
    layout->addWidget(m_events, 1);

    if (m_scene) {
        m_overlay = new SimulationOverlayItem;
        m_overlay->setVisible(false);
        m_scene->addItem(m_overlay);
        m_overlay->setLevel(m_scene->currentLevel());
        connect(m_scene, &FloorScene::currentLevelChanged, this, [this](int level) {
            if (m_overlay)
                m_overlay->setLevel(level);
        });
    }
    connect(m_run, &QPushButton::clicked, this, &SimulationPanel::runSimulation);
    connect(m_play, &QToolButton::toggled, this, &SimulationPanel::setPlaying);
    connect(m_timer, &QTimer::timeout, this, &SimulationPanel::advance);
    connect(m_slider, &QSlider::valueChanged, this, &SimulationPanel::sliderMoved);
    connect(m_events, &QListWidget::itemActivated, this,
            [this](QListWidgetItem *item) { setTime(item->data(Qt::UserRole).toDouble()); });
    connect(m_events, &QListWidget::itemClicked, this,
            [this](QListWidgetItem *item) { setTime(item->data(Qt::UserRole).toDouble()); });
    showRun(nullptr);
}

SimulationPanel::~SimulationPanel()
{
    if (m_thread) {
        m_thread->wait(); // a run is short (well under a second); its result is dropped
        delete m_thread;
    }
    delete m_overlay; // the scene would delete it too; QPointer knows if it already did
}

bool SimulationPanel::isPlaying() const { return m_timer->isActive(); }

double SimulationPanel::playbackSpeed() const { return m_speed->currentData().toDouble(); }

void SimulationPanel::setSnapshot(const SnapshotPtr &snapshot)
{
    m_snapshot = snapshot;
    updateRunButton();
    if (m_current && m_snapshot && m_current->snapshot != m_snapshot && m_current->snapshot->generation != m_snapshot->generation)
        m_summary->setText(m_summary->text().section(QLatin1Char('\n'), 0, 0)
                           + tr("\nThe query has changed since this run: Run again to follow it."));
}

void SimulationPanel::updateRunButton()
{
    const bool ready = m_snapshot && m_snapshot->pre && !m_snapshot->query.find.empty();
    m_run->setEnabled(ready && !m_thread);
    m_run->setText(m_thread ? tr("Simulating…") : tr("&Run"));
    if (!ready && !m_current)
        m_summary->setText(tr("Choose residents to find, then run the query in the simulator."));
}

void SimulationPanel::runSimulation()
{
    if (m_thread || !m_snapshot)
        return;
    struct Outcome final
    {
        std::shared_ptr<const SimulationRun> run;
        QString error;
    };
    auto outcome = std::make_shared<Outcome>();
    const SnapshotPtr snapshot = m_snapshot;
    const std::string strategy = m_strategy->currentData().toString().toStdString();
    const auto seed = static_cast<std::uint64_t>(m_seed->value());
    QThread *thread = workerThread(
        this, &m_thread,
        [outcome, snapshot, strategy, seed] {
            try {
                outcome->run = simulateQuery(snapshot, strategy, seed);
            } catch (const InputError &e) {
                QStringList lines;
                for (const Issue &issue : e.issues())
                    lines << doc::issueLine(issue, snapshot->pre->home());
                outcome->error = lines.join(QLatin1Char('\n'));
            } catch (const std::exception &e) {
                outcome->error = QString::fromUtf8(e.what());
            }
        },
        [this, outcome] { finished(outcome->run, outcome->error); });
    setPlaying(false);
    updateRunButton();
    m_summary->setText(tr("Simulating %1 with seed %2…").arg(QString::fromStdString(strategy)).arg(seed));
    thread->start();
}

void SimulationPanel::finished(std::shared_ptr<const SimulationRun> run, const QString &error)
{
    updateRunButton();
    if (!run) {
        m_summary->setText(tr("The simulation could not run: %1").arg(error));
        return;
    }
    showRun(std::move(run));
    emit simulationFinished();
}

void SimulationPanel::showRun(std::shared_ptr<const SimulationRun> run)
{
    m_current = std::move(run);
    if (m_overlay) {
        m_overlay->setRun(m_current);
        m_overlay->setVisible(m_current != nullptr);
    }
    m_slider->setEnabled(m_current != nullptr);
    m_play->setEnabled(m_current != nullptr);
    fillEvents();
    if (!m_current) {
        updateRunButton();
        return;
    }
    const SimulationResult &r = m_current->result;
    const QSignalBlocker block(m_slider);
    m_slider->setRange(int(std::floor(r.query.start)),
                       int(std::ceil(r.trace.empty() ? r.query.start : r.trace.back().time)));
    m_slider->setSingleStep(10);
    m_slider->setPageStep(300);
    m_slider->setValue(m_slider->minimum());
    const double mean = r.meanSearchTimeMinutes();
    m_summary->setText(tr("%1, seed %2: found %3 of %4 · mean search time %5 · %n region(s) entered", nullptr, r.visitedRegions())
                           .arg(QString::fromStdString(m_current->strategy))
                           .arg(m_current->seed)
                           .arg(r.found.size())
                           .arg(r.query.residents.size())
                           .arg(std::isfinite(mean) ? tr("%1 min").arg(localeformat::number(mean, 1)) : tr("–")));
    setTime(r.query.start);
}

void SimulationPanel::fillEvents()
{
    m_events->clear();
    if (!m_current)
        return;
    const SimulationResult &r = m_current->result;
    const Home &home = m_current->home();
    struct Event final
    {
        Seconds time;
        QString text;
        SimulationOverlayItem::Status kind;
    };
    std::vector<Event> events;
    for (const SimFound &f : r.found)
        events.push_back({f.time, tr("found %1 in %2 (after %3 min)")
                                      .arg(residentName(home, f.resident), regionName(home, f.region))
                                      .arg(localeformat::number((f.time - r.query.start) / 60, 1)),
                          SimulationOverlayItem::Status::Found});
    for (const SimDetection &d : r.detections)
        if (d.queried && !d.available)
            events.push_back({d.first, tr("met %1 in %2, not available").arg(residentName(home, d.resident),
                                                                             regionName(home, d.region)),
                              SimulationOverlayItem::Status::MetUnavailable});
    for (int q : r.query.residents)
        if (std::none_of(r.found.begin(), r.found.end(), [q](const SimFound &f) { return f.resident == q; }))
            events.push_back({r.query.deadline, tr("%1 not found by the deadline").arg(residentName(home, q)),
                              SimulationOverlayItem::Status::Wanted});
    std::stable_sort(events.begin(), events.end(), [](const Event &a, const Event &b) { return a.time < b.time; });
    for (const Event &e : events) {
        auto *item = new QListWidgetItem(clock(e.time) + QStringLiteral("  ") + e.text, m_events);
        item->setData(Qt::UserRole, e.time);
        item->setForeground(SimulationOverlayItem::statusColour(e.kind).darker(140));
    }
}

void SimulationPanel::setTime(Seconds t)
{
    if (!m_current)
        return;
    const Seconds clamped = std::clamp<Seconds>(t, m_slider->minimum(), m_slider->maximum());
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(int(std::lround(clamped)));
    }
    if (m_overlay)
        m_overlay->setTime(clamped);
    updateTimeLabel();
    emit playbackTimeChanged(clamped);
}

void SimulationPanel::sliderMoved(int value) { setTime(value); }

void SimulationPanel::setPlaying(bool playing)
{
    playing = playing && m_current;
    if (playing && m_slider->value() >= m_slider->maximum())
        setTime(m_slider->minimum()); // play again from the start
    if (playing && m_overlay)
        m_overlay->setVisible(true); // back on the floor if a live robot had taken its place
    playing ? m_timer->start() : m_timer->stop();
    const QSignalBlocker block(m_play);
    m_play->setChecked(playing);
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void SimulationPanel::stepAside()
{
    setPlaying(false);
    if (m_overlay)
        m_overlay->setVisible(false);
}

void SimulationPanel::advance()
{
    const Seconds now = (m_overlay ? m_overlay->time() : m_slider->value()) + playbackSpeed() * kTimerMs / 1000.0;
    setTime(now);
    if (now >= m_slider->maximum())
        setPlaying(false);
}

void SimulationPanel::updateTimeLabel()
{
    m_timeLabel->setText(clock(m_overlay ? m_overlay->time() : m_slider->value()));
}

} // namespace musb::ui
