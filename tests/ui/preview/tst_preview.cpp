// The search preview (issue 6) on the default home, offscreen: one plan per query change, one
// plan per burst of edits, the robot marker at the plan's waypoints, the heatmap's colour order,
// late results for older input dropped; screenshots of the preview as test artefacts.

#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "tools/abstracttool.h"
#include "canvas/regionitem.h"
#include "editing/featureedit.h"
#include "editing/editordocument.h"
#include "localeformat.h"
#include "homesession.h"
#include "mainwindow.h"
#include "../studiotestsupport.h"
#include "preview/heatlegend.h"
#include "preview/plantimeline.h"
#include "preview/previewcontroller.h"
#include "preview/previewexport.h"
#include "preview/previewoverlay.h"
#include "preview/searchpanel.h"
#include "preview/timebar.h"
#include "preview/trajectoryitem.h"
#include "planning/learnedbehaviour.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace musb;
using namespace musb::ui;
using musb::test::mondayQuery;
using musb::test::shotsDir;

class TestPreview : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    PreviewController *preview() const { return m_window->preview(); }

    /// Waits until the newest input is shown (the worker plans in the background).
    bool waitShown(int timeoutMs = 10000)
    {
        return QTest::qWaitFor([&] { return !preview()->isPlanning(); }, timeoutMs);
    }

    const Plan &plan() const { return *preview()->current()->plan; }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_window = test::shownWindow(QSize(1500, 950));
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        QVERIFY(waitShown());
        QVERIFY(preview()->current());
        QVERIFY(preview()->current()->pre); // the default home is valid
        QVERIFY(!preview()->current()->hasPlan()); // nobody to find yet
    }

    void queryChangeTriggersExactlyOnePlan()
    {
        QVERIFY(waitShown());
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        QSignalSpy shown(preview(), &PreviewController::snapshotChanged);
        preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, 60));
        QVERIFY(QTest::qWaitFor([&] { return shown.count() == 1; }, 10000));
        QTest::qWait(200); // nothing else may follow
        QCOMPARE(started.count(), 1);
        QCOMPARE(shown.count(), 1);
        const SnapshotPtr s = preview()->current();
        QVERIFY2(s->hasPlan(), s->issues.empty() ? "" : s->issues.front().message.c_str());
        QCOMPARE(s->query.find, (std::vector<std::string>{"r01", "r02", "r03"}));
        // The view shows it: the path item has this plan and the rooms are coloured by the heat.
        QVERIFY(m_window->previewOverlay()->trajectory()->hasPlan());
        QCOMPARE(m_window->previewOverlay()->trajectory()->robotPosition(),
                 QPointF(s->plan->waypoints.front().position.x(), s->plan->waypoints.front().position.y()));
        QCOMPARE(m_window->scene()->regionOverlay().size(), qsizetype(s->pre->floor().regionCount()));
    }

    void searchPanelCheckTriggersOnePlan()
    {
        QVERIFY(waitShown());
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        QListWidget *list = m_window->searchPanel()->residentList();
        QListWidgetItem *item = nullptr;
        for (int i = 0; i < list->count() && !item; ++i)
            if (list->item(i)->checkState() == Qt::Unchecked)
                item = list->item(i);
        QVERIFY(item);
        const std::string id = item->data(Qt::UserRole).toString().toStdString();
        item->setCheckState(Qt::Checked); // what a click on the check box does
        QVERIFY(waitShown());
        QTest::qWait(100);
        QCOMPARE(started.count(), 1);
        const std::vector<std::string> &find = preview()->current()->query.find;
        QVERIFY(std::find(find.begin(), find.end(), id) != find.end());
        item->setCheckState(Qt::Unchecked);
        QVERIFY(waitShown());
        QCOMPARE(preview()->current()->query.find, (std::vector<std::string>{"r01", "r02", "r03"}));
    }

    // The preview plans with the learned behaviour it is given (as musb plan --db does), and falls
    // back to uniform L_l when the table no longer matches the floor.
    void learnedBehaviourReachesThePlan()
    {
        QVERIFY(waitShown());
        preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, 60));
        QVERIFY(waitShown());
        const int regions = preview()->current()->pre->floor().regionCount();
        const RegionIndex garden = preview()->current()->pre->floor().indexOf("garden");
        QVERIFY(garden >= 0);
        auto learned = std::make_shared<LearnedBehaviour>(regions);
        Matrix table = Matrix::Zero(learned->slotCount(), regions);
        table.col(garden).setOnes(); // r01 was always seen in the garden
        learned->setTable("r01", table);
        preview()->setLearnedBehaviour(learned);
        QVERIFY(waitShown());
        const SnapshotPtr s = preview()->current();
        QVERIFY(s->hasPlan());
        const Seconds t = s->query.start + 600;
        QCOMPARE(s->pre->learned().distribution("r01", t)[garden], 1.0);
        QCOMPARE(s->pre->likelihood(0, t, {}).learned[garden], 1.0);

        // A table for another floor (one region fewer) is not used: uniform L_l again.
        preview()->setLearnedBehaviour(std::make_shared<LearnedBehaviour>(regions - 1));
        QVERIFY(waitShown());
        QVERIFY(std::abs(preview()->current()->pre->learned().distribution("r01", t)[garden] - 1.0 / regions) < 1e-12);
        preview()->setLearnedBehaviour(nullptr);
        QVERIFY(waitShown());
    }

    // One edit after a rest is planned as soon as the event that made it is done, not after the
    // coalescing pause; an edit right after it waits for the pause (it may begin a burst).
    void anEditAfterARestIsPlannedAtOnce()
    {
        QVERIFY(waitShown());
        doc::EditorDocument *document = m_window->document();
        const int index = document->regionIndex(QStringLiteral("games"));
        QVERIFY(index >= 0);
        auto rename = [&](const std::string &name) {
            musb::Region r = document->home().regions[size_t(index)];
            r.name = name;
            document->undoStack()->push(new doc::ChangeRegion(document, QStringLiteral("rename"), {{index, r}}, {}));
        };
        preview()->setCoalesceInterval(1000);
        QTest::qWait(1100); // a rest longer than the pause
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        rename("Games room A");
        QTRY_COMPARE_WITH_TIMEOUT(started.count(), 1, 800); // the pause would take 1000 ms
        rename("Games room B");
        QTest::qWait(300);
        QCOMPARE(started.count(), 1); // within the pause of the first: coalesced
        QTRY_COMPARE_WITH_TIMEOUT(started.count(), 2, 5000);
        QVERIFY(waitShown());
        preview()->setCoalesceInterval(30);
        QCOMPARE(preview()->current()->pre->home().regions[size_t(index)].name, std::string("Games room B"));
    }

    void burstOfEditsProducesOnePlanForTheLastState()
    {
        QVERIFY(waitShown());
        doc::EditorDocument *document = m_window->document();
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        QSignalSpy shown(preview(), &PreviewController::snapshotChanged);
        const int index = document->regionIndex(QStringLiteral("games"));
        QVERIFY(index >= 0);
        for (int k = 1; k <= 10; ++k) { // as fast as a user can type a name, faster
            musb::Region r = document->home().regions[size_t(index)];
            r.name = "Games room " + std::to_string(k);
            document->undoStack()->push(new doc::ChangeRegion(document, QStringLiteral("rename"), {{index, r}}, {}));
        }
        QVERIFY(QTest::qWaitFor([&] { return shown.count() >= 1; }, 10000));
        QTest::qWait(200);
        QCOMPARE(started.count(), 1);
        QCOMPARE(shown.count(), 1);
        QCOMPARE(preview()->current()->pre->home().regions[size_t(index)].name, std::string("Games room 10"));
        QVERIFY(preview()->current()->hasPlan());
    }

    void pacedBurstOfQueryChangesPlansOnce()
    {
        QVERIFY(waitShown());
        preview()->setCoalesceInterval(300);
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        for (int minutes = 30; minutes <= 45; minutes += 5) { // typing a deadline, key by key
            preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, minutes));
            QTest::qWait(15);
        }
        QVERIFY(waitShown());
        preview()->setCoalesceInterval(30);
        QCOMPARE(started.count(), 1);
        QCOMPARE(preview()->current()->query.deadline, 13.5 * 3600 + 45 * 60);
        QCOMPARE(plan().steps, 45 * 60 / 10);
        preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, 60));
        QVERIFY(waitShown());
    }

    void sliderPutsRobotAtWaypoint_data()
    {
        QTest::addColumn<double>("fraction");
        for (double f : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0})
            QTest::addRow("%.2f", f) << f;
    }

    void sliderPutsRobotAtWaypoint()
    {
        QFETCH(double, fraction);
        QVERIFY(waitShown());
        const Plan &p = plan();
        const size_t i = size_t(std::lround(fraction * double(p.waypoints.size() - 1)));
        const Waypoint &w = p.waypoints[i];
        QSlider *slider = m_window->timeBar()->slider();
        slider->setValue(int(std::lround(w.time - p.query.start))); // as a drag of the handle ends
        QCOMPARE(preview()->time(), w.time);
        const QPointF at = m_window->previewOverlay()->trajectory()->robotPosition();
        QVERIFY2(std::hypot(at.x() - w.position.x(), at.y() - w.position.y()) < 1e-6,
                 qPrintable(QStringLiteral("marker at (%1, %2), waypoint (%3, %4)")
                                .arg(at.x()).arg(at.y()).arg(w.position.x()).arg(w.position.y())));
    }

    void timelineClickMovesTheSlider()
    {
        QVERIFY(waitShown());
        PlanTimeline *timeline = m_window->timeBar()->timeline();
        const Seconds target = plan().query.start + 0.4 * (plan().query.deadline - plan().query.start);
        QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(std::lround(timeline->xAt(target))), timeline->height() / 3));
        QVERIFY(std::abs(preview()->time() - target) <= (plan().query.deadline - plan().query.start) / timeline->width() + 1);
        QCOMPARE(m_window->timeBar()->slider()->value(), int(std::lround(preview()->time() - plan().query.start)));
    }

    // The strip names a room as the floor does where the name fits its bar ("Main wing corridor
    // 1", not "c02"), its id where only that fits.
    void timelineNamesRoomsByTheirNames()
    {
        preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, 60));
        QVERIFY(waitShown());
        PlanTimeline *timeline = m_window->timeBar()->timeline();
        const Home &home = preview()->current()->pre->home();
        int searches = 0;
        for (const doc::PlanSequence &s : timeline->sequences()) {
            if (s.kind != ActionKind::Search || s.connector >= 0)
                continue;
            ++searches;
            const Region &region = home.regions[size_t(s.region)];
            QCOMPARE(timeline->label(s, false, true), QString::fromStdString(region.name));
            QCOMPARE(timeline->label(s, false), QString::fromStdString(region.id));
        }
        QVERIFY(searches > 0);
    }

    void heatmapColourOrderFollowsReward_data()
    {
        QTest::addColumn<double>("minutes");
        for (double m : {0.0, 7.0, 21.5, 40.0, 59.0})
            QTest::addRow("+%.1f min", m) << m;
    }

    void heatmapColourOrderFollowsReward()
    {
        QFETCH(double, minutes);
        QVERIFY(waitShown());
        const SnapshotPtr s = preview()->current();
        const Plan &p = *s->plan;
        preview()->setTime(p.query.start + minutes * 60);
        const int step = std::min(p.steps - 1, int(std::floor(minutes * 60 / p.dt)));
        // Reward per m² (Eq. 17 before δ) from the plan's own matrix and the floor's areas.
        const Floor &floor = s->pre->floor();
        std::vector<std::pair<Real, int>> byReward;
        for (RegionIndex r = 0; r < floor.regionCount(); ++r)
            byReward.push_back({p.regionLikelihood(step, r) / floor.area(r), r});
        std::sort(byReward.begin(), byReward.end());
        // White → red: the green channel falls as the value rises.
        auto green = [&](int r) {
            const int item = m_window->document()->regionIndex(QString::fromStdString(floor.regionId(r)));
            return m_window->scene()->regionItem(item)->fill().greenF();
        };
        const Real max = byReward.back().first;
        QVERIFY(max > 0);
        for (size_t k = 1; k < byReward.size(); ++k) {
            const auto &[lo, rlo] = byReward[k - 1];
            const auto &[hi, rhi] = byReward[k];
            if (hi - lo > 1e-9 * max)
                QVERIFY2(green(rhi) < green(rlo) + 1e-3,
                         qPrintable(QStringLiteral("%1 (%2) is not redder than %3 (%4)")
                                        .arg(QString::fromStdString(floor.regionId(rhi))).arg(hi)
                                        .arg(QString::fromStdString(floor.regionId(rlo))).arg(lo)));
        }
        QCOMPARE(green(byReward.back().second), doc::PlanRenderer::heatColour(1, 1).greenF());
    }

    void lateResultForOlderInputIsNotShown()
    {
        QVERIFY(waitShown());
        const SnapshotPtr shown = preview()->current();
        auto older = std::make_shared<PreviewSnapshot>(*shown);
        older->generation = shown->generation - 1;
        older->plan.reset();
        QSignalSpy changed(preview(), &PreviewController::snapshotChanged);
        // Queued, as the worker delivers it.
        QMetaObject::invokeMethod(preview(), "acceptSnapshot", Qt::QueuedConnection,
                                  Q_ARG(musb::ui::SnapshotPtr, SnapshotPtr(older)));
        QTest::qWait(50);
        QCOMPARE(changed.count(), 0);
        QCOMPARE(preview()->current(), shown);
        QVERIFY(m_window->previewOverlay()->trajectory()->hasPlan());
        // The same for input that is older than the newest although the worker has not answered yet.
        preview()->setQuery(mondayQuery({"r02", "r01"}, 60));
        const SnapshotPtr stale = std::make_shared<PreviewSnapshot>(*shown); // for the old query
        QVERIFY(QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 10000));
        QVERIFY(!preview()->acceptSnapshot(stale));
        QCOMPARE(preview()->current()->query.find, (std::vector<std::string>{"r02", "r01"}));
        // A newer one is shown (the check above can fail).
        auto newer = std::make_shared<PreviewSnapshot>(*preview()->current());
        newer->generation = preview()->current()->generation + 1;
        QVERIFY(preview()->acceptSnapshot(newer));
        preview()->setQuery(mondayQuery({"r01", "r02", "r03"}, 60));
        QVERIFY(waitShown());
    }

    void robotPositionCheckboxWaitsForTheRobot()
    {
        QCheckBox *use = m_window->searchPanel()->useRobotCheck();
        QVERIFY(!use->isEnabled());
        m_window->searchPanel()->setRobotRegion(QStringLiteral("dining"));
        QVERIFY(use->isEnabled());
        use->setChecked(true);
        QCOMPARE(preview()->query().from, std::string("dining"));
        QVERIFY(waitShown());
        QCOMPARE(preview()->current()->plan->from, preview()->current()->pre->floor().indexOf("dining"));
        m_window->searchPanel()->setRobotRegion(QStringLiteral("games"));
        QCOMPARE(preview()->query().from, std::string("games"));
        use->setChecked(false);
        QVERIFY(waitShown());
    }

    void suggestedOrderIsEarliestAvailableFirst()
    {
        QVERIFY(waitShown());
        SearchPanel *panel = m_window->searchPanel();
        const QStringList chosen{"r07", "r03", "r12", "r01", "r20", "r15"};
        panel->setResidents(chosen);
        QVERIFY(waitShown());
        panel->suggestOrder();
        const QStringList ordered = panel->checkedResidents();
        QCOMPARE(QSet<QString>(ordered.begin(), ordered.end()), QSet<QString>(chosen.begin(), chosen.end()));
        const SnapshotPtr s = preview()->current();
        const Query &q = preview()->query();
        auto firstAvailable = [&](const QString &id) {
            const int r = s->pre->home().residentIndex(id.toStdString());
            for (Seconds t = q.start; t < q.deadline; t += 1)
                if (s->pre->availability(r, t) > 0.5)
                    return t;
            return kDaySeconds;
        };
        for (qsizetype k = 1; k < ordered.size(); ++k)
            QVERIFY2(firstAvailable(ordered[k - 1]) <= firstAvailable(ordered[k]) + 10, // Δt grid
                     qPrintable(ordered.join(u',')));
        panel->setResidents({"r01", "r02", "r03"});
        QVERIFY(waitShown());
    }

    void plannerIsBeliefByDefaultAndSwitches()
    {
        // SPEC §13: the preview plans with musb-belief, says so, and the user may switch to musb.
        QVERIFY(waitShown());
        auto *combo = m_window->findChild<QComboBox *>(QStringLiteral("PlannerCombo"));
        QVERIFY(combo);
        QCOMPARE(preview()->planner(), PlannerId::MusbBelief);
        QCOMPARE(combo->currentData().toInt(), int(PlannerId::MusbBelief));
        preview()->setQuery(mondayQuery({"r03", "r07", "r12"}, 60));
        QVERIFY(waitShown());
        QCOMPARE(preview()->current()->planner, PlannerId::MusbBelief);
        QVERIFY(preview()->current()->hasPlan());
        const int beliefVisits = int(plan().visits.size());
        // Its searches end when it expects to have found them, and the panel says when.
        auto *status = m_window->findChild<QLabel *>(QStringLiteral("SearchStatus"));
        QVERIFY(status);
        QTRY_VERIFY(status->text().contains(QStringLiteral("Plan by musb-belief")));
        QCOMPARE(plan().actions.back().kind, ActionKind::Rest);
        const auto lastSearch = std::find_if(plan().actions.rbegin(), plan().actions.rend(),
                                             [](const PlannedAction &a) { return a.kind != ActionKind::Rest; });
        const QString until = localeformat::timeOfDay(lastSearch->time + plan().dt);
        QVERIFY2(until != localeformat::timeOfDay(preview()->current()->query.deadline), qPrintable(until));
        QVERIFY2(status->text().contains(QStringLiteral("searched until ") + until), qPrintable(status->text()));
        QSignalSpy started(preview(), &PreviewController::planningStarted);
        combo->setCurrentIndex(combo->findData(int(PlannerId::Musb))); // as the user picks it
        QVERIFY(waitShown());
        QCOMPARE(started.count(), 1);
        QCOMPARE(preview()->planner(), PlannerId::Musb);
        QCOMPARE(preview()->current()->planner, PlannerId::Musb);
        QVERIFY(preview()->current()->hasPlan());
        QTRY_VERIFY(status->text().contains(QStringLiteral("Plan by musb:")));
        // The paper's planner searches the whole window.
        QVERIFY2(status->text().contains(QStringLiteral("searched until ")
                                         + localeformat::timeOfDay(preview()->current()->query.deadline)),
                 qPrintable(status->text()));
        qInfo("regions entered in 60 min: musb-belief %d, musb %d", beliefVisits, int(plan().visits.size()));
        preview()->setPlanner(PlannerId::MusbBelief); // and back, the combo following
        QVERIFY(waitShown());
        QCOMPARE(combo->currentData().toInt(), int(PlannerId::MusbBelief));
        QCOMPARE(preview()->current()->planner, PlannerId::MusbBelief);
    }

    void legendValuesNeverOverlap()
    {
        // The colour scale's values side by side as far as they fit, the ends always: "0.0170.022"
        // on a narrow bar is what a nurse could not read.
        const QFontMetrics fm(m_window->font());
        const int space = fm.horizontalAdvance(QLatin1Char(' '));
        for (const double max : {0.022, 0.0056, 1.0, 12345.0, -1.0})
            for (const int width : {60, 120, 168, 600}) {
                const QRect bar(10, 0, width, 14);
                const std::vector<HeatLegend::TickLabel> labels = HeatLegend::tickLabels(max, bar, fm);
                const QString what = QStringLiteral("max %1, bar %2 px").arg(max).arg(width);
                QVERIFY2(labels.size() >= 2, qPrintable(what));
                QCOMPARE(labels.front().text, max < 0 ? QStringLiteral("–") : QStringLiteral("0"));
                QCOMPARE(labels.back().text, max < 0 ? QStringLiteral("–") : QString::number(max, 'g', 2));
                for (size_t i = 1; i < labels.size(); ++i)
                    QVERIFY2(labels[i - 1].left + labels[i - 1].width + space <= labels[i].left,
                             qPrintable(what + QStringLiteral(": ") + labels[i - 1].text + QStringLiteral(" touches ")
                                        + labels[i].text));
                if (width == 600)
                    QCOMPARE(labels.size(), size_t(5));
            }
    }

    void screenshotsAndExports()
    {
        QVERIFY(waitShown());
        preview()->setQuery(mondayQuery({"r01", "r04", "r09"}, 45));
        QVERIFY(waitShown());
        preview()->setTime(plan().query.start + 14 * 60);
        {
            // At 13:44 the robot waits in c02, between the small rooms it searched (p09 twice,
            // the nurse's room), for r01's nap to end. No badge is under the robot marker and none
            // hides another, at any zoom; zoomed out, two badges would be under it: they sit above
            // it, one above the other.
            // Every badge lies inside the item's bounding rectangle at the view's zoom (else the
            // view would leave pieces of it behind as it repaints).
            TrajectoryItem *path = m_window->previewOverlay()->trajectory();
            const qreal shown = m_window->findChild<FloorView *>()->pixelsPerMetre();
            QFont bold;
            bold.setBold(true);
            for (const qreal zoom : {3.0, 6.0, 12.6, 30.0}) {
                path->setPixelsPerMetre(zoom);
                const QTransform toDevice = QTransform::fromScale(zoom, -zoom);
                const QPointF robot = toDevice.map(path->robotPosition());
                const std::vector<QRectF> rects = path->badgeRects(toDevice, bold);
                QVERIFY(!rects.empty());
                int atRing = 0, moved = 0;
                std::vector<bool> wasMoved;
                for (size_t i = 0; i < rects.size(); ++i) {
                    const QRectF &r = rects[i];
                    const QRectF inScene = toDevice.inverted().mapRect(r);
                    QVERIFY2(path->boundingRect().contains(inScene),
                             qPrintable(QStringLiteral("zoom %1: badge %2 reaches past the bounding rectangle").arg(zoom).arg(i)));
                    const QPointF nearest(std::clamp(robot.x(), r.left(), r.right()), std::clamp(robot.y(), r.top(), r.bottom()));
                    QVERIFY2(QLineF(robot, nearest).length() >= TrajectoryItem::kRobotRing - 1e-9,
                             qPrintable(QStringLiteral("zoom %1: a badge under the robot").arg(zoom)));
                    atRing += std::abs(r.bottom() - (robot.y() - TrajectoryItem::kRobotRing)) < 1e-9 ? 1 : 0;
                    const bool isMoved = std::abs(r.center().x() - robot.x()) < 1e-9 && r.bottom() < robot.y();
                    moved += isMoved ? 1 : 0;
                    wasMoved.push_back(isMoved);
                    for (size_t j = 0; j < i; ++j) // zoomed out, the rooms' own badges may touch
                        QVERIFY2((zoom < 12 && !isMoved && !wasMoved[j]) || !r.intersects(rects[j]),
                                 qPrintable(QStringLiteral("zoom %1: badges %2 and %3 overlap")
                                                .arg(zoom)
                                                .arg(j)
                                                .arg(i)));
                }
                // Nor does a badge hide its room's name where the room has space for both.
                const musb::Home &home = preview()->current()->pre->home();
                const QFontMetricsF nameMetrics(QFont{});
                int named = 0;
                for (const musb::Region &region : home.regions) {
                    QPolygonF ring;
                    for (const musb::Point &p : region.polygon.outer())
                        ring << QPointF(p.x(), p.y());
                    const QRectF room = toDevice.mapRect(ring.boundingRect());
                    const QRectF name = RegionItem::labelRect(room, nameMetrics, QString::fromStdString(region.name),
                                                              FloorScene::roomSubtitle(home, region.id));
                    for (size_t i = 0; i < rects.size(); ++i)
                        if (!name.isNull() && room.contains(rects[i]) && room.height() >= name.height() + rects[i].height() + 4) {
                            ++named;
                            QVERIFY2(!rects[i].intersects(name),
                                     qPrintable(QStringLiteral("zoom %1: a badge hides %2").arg(zoom).arg(QString::fromStdString(region.name))));
                        }
                }
                if (zoom > 12)
                    QVERIFY2(named >= 2, qPrintable(QString::number(named))); // the TV room and the nurse's, at least
                if (zoom == 6.0) {
                    QCOMPARE(moved, 2);
                    QCOMPARE(atRing, 1);
                }
            }
            path->setPixelsPerMetre(shown);
        }
        // The preview as a nurse sees it: the editing docks closed, the floor filling the canvas.
        for (const char *name : {"ScheduleDock", "ProblemsDock", "PropertiesDock", "ClassesDock", "HistoryDock"})
            if (auto *dock = m_window->findChild<QDockWidget *>(QLatin1String(name)))
                dock->hide();
        m_window->resize(1700, 1000);
        QTest::qWait(50);
        m_window->fitToFloor();
        QTest::qWait(100);
        const QString dir = shotsDir();
        QVERIFY(m_window->grab().save(dir + QStringLiteral("/preview-window.png")));
        QVERIFY(m_window->centralWidget()->grab().save(dir + QStringLiteral("/preview-canvas.png")));
        m_window->previewOverlay()->setMode(HeatMode::Combined);
        QVERIFY(m_window->centralWidget()->grab().save(dir + QStringLiteral("/preview-likelihood.png")));
        m_window->previewOverlay()->setMode(HeatMode::Reward);
        for (const char *suffix : {"png", "svg", "pdf"}) {
            const QString path = dir + QStringLiteral("/preview-export.") + QLatin1String(suffix);
            QString error;
            QVERIFY2(PreviewExport::write(*preview()->current(), preview()->time(), path, PreviewExport::formatOf(path), &error),
                     qPrintable(error));
            QVERIFY(QFileInfo(path).size() > 1000);
        }
        QImage exported(dir + QStringLiteral("/preview-export.png"));
        QCOMPARE(exported.width(), int(doc::PlanRenderer::kSceneWidth));
        // Hiding the overlays restores the class colours and hides the path.
        m_window->previewOverlay()->setShown(false);
        QVERIFY(m_window->scene()->regionOverlay().isEmpty());
        QVERIFY(!m_window->previewOverlay()->trajectory()->isVisible());
        m_window->previewOverlay()->setShown(true);
        QVERIFY(!m_window->scene()->regionOverlay().isEmpty());
    }
};

QTEST_MAIN(TestPreview)
#include "tst_preview.moc"
