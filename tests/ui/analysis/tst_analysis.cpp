// The preview's analysis offscreen: the plots carry Plan::priority and weights that sum to 1, the
// simulation panel plays a seeded run back with the robot where the trace has it, the experiment
// dialog fills Table 2 for a small grid, exports the CLI's CSV and stops promptly on Cancel.

#include "analysis/analysisdocks.h"
#include "analysis/experimentdialog.h"
#include "analysis/plotspanel.h"
#include "analysis/simulationoverlayitem.h"
#include "analysis/simulationpanel.h"
#include "analysis/timeplotwidget.h"
#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "language.h"
#include "document/homefile.h"
#include "simulation/experiment.h"
#include "preview/previewcontroller.h"
#include "tools/abstracttool.h"
#include "planning/planner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QSignalSpy>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>

using namespace musb;
using namespace musb::ui;

namespace {

QString shot(const QString &name)
{
    QDir().mkpath(QStringLiteral(MUSB_BINARY_DIR "/shots"));
    return QStringLiteral(MUSB_BINARY_DIR "/shots/") + name;
}

} // namespace

class TestAnalysis : public QObject
{
    Q_OBJECT

    doc::HomeDocument m_document;
    std::shared_ptr<const Precomputation> m_pre;
    SnapshotPtr m_snapshot;

    SnapshotPtr snapshotFor(Query query)
    {
        auto s = std::make_shared<PreviewSnapshot>();
        s->generation = 1;
        s->pre = m_pre;
        query.date = m_pre->date();
        s->query = query;
        Planner planner(*m_pre);
        s->plan = std::make_shared<Plan>(planner.plan(query));
        return s;
    }

private slots:
    void initTestCase()
    {
        doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
        QVERIFY(loaded.ok());
        m_document = *loaded.document;
        m_pre = std::make_shared<Precomputation>(m_document.home, *Date::parse("2024-05-06"));
        Query q;
        q.find = {"r01", "r02", "r03"};
        q.start = 13.5 * 3600;
        q.deadline = 14.5 * 3600;
        q.from = m_document.home.robotStartRegion;
        m_snapshot = snapshotFor(q);
    }

    void priorityPlotIsThePlans()
    {
        PlotsPanel panel;
        panel.setSnapshot(m_snapshot);
        const Plan &plan = *m_snapshot->plan;
        const std::vector<doc::TimeSeries> &series = panel.priorityWidget()->plot().series();
        QCOMPARE(int(series.size()), plan.priority.rows());
        for (int q = 0; q < plan.priority.rows(); ++q) {
            QCOMPARE(int(series[size_t(q)].points.size()), plan.steps + 1); // closed at the deadline
            for (int i = 0; i < plan.steps; ++i) {
                QCOMPARE(series[size_t(q)].points[size_t(i)].x(), plan.query.start + i * plan.dt);
                QCOMPARE(series[size_t(q)].points[size_t(i)].y(), plan.priority(q, i));
            }
        }
    }

    void weightsSumToOne_data()
    {
        QTest::addColumn<int>("choice");
        QTest::newRow("first") << 0;
        QTest::newRow("second") << 1;
        QTest::newRow("third") << 2;
    }

    void weightsSumToOne()
    {
        QFETCH(int, choice);
        PlotsPanel panel;
        panel.setSnapshot(m_snapshot);
        QCOMPARE(panel.residentChooser()->count(), 3);
        panel.residentChooser()->setCurrentIndex(choice);
        const doc::TimePlot &plot = panel.weightsWidget()->plot();
        const Resident &r = m_document.home.residents[size_t(choice)];
        QVERIFY(plot.title().contains(QString::fromStdString(r.name)));
        QCOMPARE(plot.series().size(), size_t(4));
        const size_t samples = plot.series().front().points.size();
        QCOMPARE(samples, size_t(3600 / PlotsPanel::kWeightsStep) + 1);
        for (size_t i = 0; i < samples; ++i) {
            double sum = 0;
            for (const doc::TimeSeries &s : plot.series())
                sum += s.points[i].y();
            QVERIFY2(std::abs(sum - 1) < 1e-9, qPrintable(QStringLiteral("sample %1: %2").arg(i).arg(sum, 0, 'g', 17)));
        }
        // The choice survives a new snapshot of the same query.
        panel.setSnapshot(snapshotFor(m_snapshot->query));
        QCOMPARE(panel.residentChooser()->currentIndex(), choice);
    }

    void plotsScreenshot()
    {
        PlotsPanel panel;
        panel.resize(1000, 720);
        panel.setSnapshot(m_snapshot);
        panel.setTime(m_snapshot->query.start + 25 * 60);
        QCOMPARE(panel.priorityWidget()->plot().cursor().value(), m_snapshot->query.start + 25 * 60);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.grab().save(shot(QStringLiteral("plots.png"))));
        // A click in the priority plot asks for the time under it.
        QSignalSpy requested(&panel, &PlotsPanel::timeRequested);
        TimePlotWidget *w = panel.priorityWidget();
        const QPointF at = w->plot().map(QRectF(w->rect()), m_snapshot->query.start + 40 * 60, 0.5);
        QTest::mouseClick(w, Qt::LeftButton, {}, at.toPoint());
        QCOMPARE(requested.count(), 1);
        QVERIFY(std::abs(requested.first().first().value<Seconds>() - (m_snapshot->query.start + 40 * 60)) < 30);
    }

    void simulationPlayback_data()
    {
        QTest::addColumn<QString>("strategy");
        QTest::addColumn<int>("seed");
        QTest::newRow("musb") << "musb" << 3;
        QTest::newRow("musb-memory") << "musb-memory" << 4;
        QTest::newRow("musb-belief") << "musb-belief" << 7;
        QTest::newRow("oracle") << "oracle" << 8;
        QTest::newRow("wiw") << "wiw" << 5;
        QTest::newRow("random") << "random" << 6;
    }

    void simulationPlayback()
    {
        QFETCH(QString, strategy);
        QFETCH(int, seed);
        doc::EditorDocument document(m_document);
        FloorScene scene(&document);
        SimulationPanel panel(&scene);
        QVERIFY(!panel.runButton()->isEnabled());
        panel.setSnapshot(m_snapshot);
        QVERIFY(panel.runButton()->isEnabled());
        panel.strategyBox()->setCurrentIndex(panel.strategyBox()->findData(strategy));
        QCOMPARE(panel.strategyBox()->currentData().toString(), strategy);
        panel.seedBox()->setValue(seed);
        QSignalSpy done(&panel, &SimulationPanel::simulationFinished);
        QTest::mouseClick(panel.runButton(), Qt::LeftButton);
        QVERIFY(panel.isRunning());
        QVERIFY(done.wait(60000));
        QVERIFY(!panel.isRunning());
        const std::shared_ptr<const SimulationRun> run = panel.currentRun();
        QVERIFY(run);
        QCOMPARE(QString::fromStdString(run->strategy), strategy);
        QCOMPARE(run->seed, std::uint64_t(seed));
        QVERIFY(panel.overlay()->isVisible());
        QCOMPARE(panel.overlay()->scene(), &scene);
        QVERIFY(run->result.trace.size() > 10);

        // The slider's time puts the robot where the trace has it: the last frame at or before t.
        const std::vector<TraceFrame> &trace = run->result.trace;
        for (double minutes : {0.0, 3.5, 11.0, 1000.0}) {
            const int t = int(std::min<double>(panel.slider()->maximum(), run->result.query.start + minutes * 60));
            panel.slider()->setValue(t);
            const TraceFrame *expected = &trace.front();
            for (const TraceFrame &f : trace)
                if (f.time <= t)
                    expected = &f;
            QCOMPARE(panel.overlay()->time(), Seconds(t));
            QCOMPARE(panel.overlay()->robotPosition(), QPointF(expected->robot.x(), expected->robot.y()));
        }
        // A seeded run is reproducible: the same seed, the same robot path.
        const std::shared_ptr<const SimulationRun> again = simulateQuery(m_snapshot, strategy.toStdString(), seed);
        QCOMPARE(again->result.trace.size(), trace.size());
        QCOMPARE(again->result.trace.back().robot.x(), trace.back().robot.x());
        QCOMPARE(again->result.found.size(), run->result.found.size());

        // Play advances the time; pause stops it.
        panel.setTime(run->result.query.start);
        panel.playButton()->click();
        QVERIFY(panel.isPlaying());
        QTRY_VERIFY(panel.overlay()->time() > run->result.query.start);
        panel.playButton()->click();
        QVERIFY(!panel.isPlaying());
    }

    void simulationScreenshot()
    {
        doc::EditorDocument document(m_document);
        FloorScene scene(&document);
        SimulationPanel panel(&scene);
        panel.setSnapshot(m_snapshot);
        panel.seedBox()->setValue(3);
        QSignalSpy done(&panel, &SimulationPanel::simulationFinished);
        panel.runSimulation();
        QVERIFY(done.wait(60000));
        const SimulationResult &r = panel.currentRun()->result;
        // Show the moment of the first find if any, else a quarter of the way through.
        const Seconds t = r.found.empty() ? r.query.start + (r.query.deadline - r.query.start) / 4 : r.found.front().time + 5;
        panel.setTime(t);
        FloorView view;
        view.setScene(&scene);
        view.resize(1400, 900);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.fitRect(scene.floorBounds());
        QVERIFY(view.grab().save(shot(QStringLiteral("playback-floor.png"))));
        panel.resize(520, 520);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.grab().save(shot(QStringLiteral("playback-panel.png"))));
    }

    // Issue 29, item 6: before a run the bar said "0 of 100 runs" (its default range) whatever
    // the grid; it counts the grid in the fields, and follows them.
    void experimentShowsTheGridsCountBeforeARun()
    {
        Language::setChosen(QStringLiteral("en")); // as the studio starts: "6 runs", not "6 run(s)"
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
        ExperimentDialog dialog(m_pre);
        const auto expected = [&dialog] {
            QString error;
            const std::optional<ExperimentOptions> o = dialog.options(&error);
            return o ? int(o->strategies.size() * o->ns.size() * o->deadlinesMin.size()) * o->runs : -1;
        };
        const int paper = expected();
        QVERIFY(paper > 100);
        QCOMPARE(dialog.progressBar()->maximum(), paper);
        QCOMPARE(dialog.progressBar()->text(), QStringLiteral("0 of %1 runs").arg(paper));
        dialog.nsEdit()->setText(QStringLiteral("5, 10"));
        dialog.runsBox()->setValue(7);
        dialog.strategyBox(QStringLiteral("oracle"))->setChecked(true);
        const int changed = expected();
        QVERIFY(changed != paper);
        QCOMPARE(dialog.progressBar()->text(), QStringLiteral("0 of %1 runs").arg(changed));
        dialog.resize(1366, 740);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(shot(QStringLiteral("experiment-grid-count.png"))));
        dialog.deadlinesEdit()->setText(QStringLiteral("ten"));
        QCOMPARE(dialog.progressBar()->text(), QStringLiteral("the grid's fields are not complete"));
        dialog.deadlinesEdit()->setText(QStringLiteral("10, 20"));
        dialog.daysBox()->setValue(3);
        QCOMPARE(dialog.progressBar()->text(), QStringLiteral("0 of 3 days, %1 runs a day").arg(expected()));
    }

    void experimentSmallGrid()
    {
        ExperimentDialog dialog(m_pre);
        QCOMPARE(dialog.runsBox()->value(), 20); // SPEC §7's defaults
        QCOMPARE(dialog.nsEdit()->text(), QStringLiteral("5, 10, 15"));
        dialog.nsEdit()->setText(QStringLiteral("2"));
        dialog.deadlinesEdit()->setText(QStringLiteral("10"));
        dialog.runsBox()->setValue(2);
        dialog.seedBox()->setValue(7);
        // The paper's three and the studio's planner are checked; run two of them.
        QVERIFY(dialog.strategyBox(QStringLiteral("musb-belief"))->isChecked());
        QVERIFY(dialog.strategyBox(QStringLiteral("random"))->isChecked());
        QVERIFY(!dialog.strategyBox(QStringLiteral("oracle"))->isChecked());
        dialog.strategyBox(QStringLiteral("random"))->setChecked(false);
        dialog.strategyBox(QStringLiteral("musb-belief"))->setChecked(false);
        QVERIFY(dialog.strategyBox(QStringLiteral("musb"))->isChecked());
        QVERIFY(dialog.strategyBox(QStringLiteral("wiw"))->isChecked());
        QSignalSpy done(&dialog, &ExperimentDialog::experimentFinished);
        QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
        QVERIFY(dialog.isRunning());
        QVERIFY(done.wait(60000));
        QVERIFY(dialog.result());
        QVERIFY(!dialog.result()->cancelled);
        QCOMPARE(dialog.result()->runs.size(), size_t(4)); // 2 strategies × 1 N × 1 deadline × 2 runs
        QCOMPARE(dialog.table()->rowCount(), 2);            // Table 2: one row per strategy and N
        QCOMPARE(dialog.table()->item(0, 0)->text(), QStringLiteral("musb"));
        QCOMPARE(dialog.table()->item(1, 0)->text(), QStringLiteral("wiw"));
        QCOMPARE(dialog.table()->item(0, 1)->text(), QStringLiteral("2"));
        QCOMPARE(dialog.progressBar()->value(), 4);

        // The CSV is `musb experiment --csv`'s: the same options run through Experiment directly.
        QTemporaryDir dir;
        const QString csvPath = dir.filePath(QStringLiteral("runs.csv"));
        QVERIFY(dialog.exportCsv(csvPath));
        QFile csv(csvPath);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QByteArray written = csv.readAll();
        ExperimentOptions o;
        o.ns = {2};
        o.deadlinesMin = {10};
        o.runs = 2;
        o.seed = 7;
        o.strategies = {"musb", "wiw"};
        o.simulation = SimulationOptions::forHome(m_pre->home());
        const ExperimentResult direct = Experiment(*m_pre, o).run();
        QCOMPARE(written, QByteArray::fromStdString(direct.csv()));
        QVERIFY(written.startsWith("strategy,n,deadline_min,run,seed,found,success_rate,mean_search_time_min,visited_regions,censored_time_min\n"));
        QCOMPARE(written.count('\n'), 5);
        QVERIFY(dialog.exportPng(dir.filePath(QStringLiteral("chart.png"))));
        QVERIFY(!QImage(dir.filePath(QStringLiteral("chart.png"))).isNull());
    }

    void experimentManyDays()
    {
        // SPEC §15 in the studio: days, a world with habits and staff sightings; the chart by
        // day, the learner run with and without its learning, the last day in the table.
        ExperimentDialog dialog(m_pre);
        dialog.nsEdit()->setText(QStringLiteral("3"));
        dialog.deadlinesEdit()->setText(QStringLiteral("20"));
        dialog.runsBox()->setValue(2);
        for (const char *s : {"musb", "random"})
            dialog.strategyBox(QLatin1String(s))->setChecked(false);
        QVERIFY(dialog.strategyBox(QStringLiteral("musb-belief"))->isChecked());
        dialog.daysBox()->setValue(3);
        dialog.worldBox()->setCurrentIndex(dialog.worldBox()->findData(QStringLiteral("habits")));
        dialog.staffBox()->setValue(5);
        dialog.resize(1366, 740);
        dialog.show();
        QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
        QVERIFY(dialog.isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 120000);
        QVERIFY2(dialog.daysResult(), qPrintable(dialog.statusLabel()->text()));
        QCOMPARE(dialog.daysResult()->days.size(), size_t(3));
        QCOMPARE(dialog.daysResult()->options.grid.simulation.staffSightings, 5);
        QVERIFY(dialog.daysResult()->options.grid.simulation.residents.habits);
        QCOMPARE(dialog.progressBar()->value(), 3);
        QCOMPARE(dialog.progressBar()->text(), QStringLiteral("3 of 3 days"));
        // The last day: wiw, musb-belief and musb-belief+learned, one N each.
        QStringList names;
        for (int r = 0; r < dialog.table()->rowCount(); ++r)
            names << dialog.table()->item(r, 0)->text();
        QVERIFY2(names.contains(QStringLiteral("musb-belief+learned")), qPrintable(names.join(u',')));
        QVERIFY(names.contains(QStringLiteral("musb-belief")));
        QTemporaryDir dir;
        const QString png = dir.filePath(QStringLiteral("days.png"));
        QVERIFY(dialog.exportPng(png));
        QVERIFY(QImage(png).width() > 500 && QImage(png).height() > 700); // one N: two panels, one above the other
        QVERIFY(dialog.grab().save(shot(QStringLiteral("experiment-days.png"))));
    }

    void experimentBadInput()
    {
        ExperimentDialog dialog(m_pre);
        dialog.nsEdit()->setText(QStringLiteral("five"));
        dialog.start();
        QVERIFY(!dialog.isRunning());
        QVERIFY(dialog.statusLabel()->text().contains(QStringLiteral("N:")));
        dialog.nsEdit()->setText(QStringLiteral("500"));
        dialog.start();
        QVERIFY(!dialog.isRunning());
        QVERIFY(dialog.statusLabel()->text().contains(QStringLiteral("500")));
    }

    void experimentCancel()
    {
        ExperimentDialog dialog(m_pre); // the paper's whole grid: 3 × 3 × 7 × 20 = 1,260 runs
        QSignalSpy done(&dialog, &ExperimentDialog::experimentFinished);
        dialog.start();
        QVERIFY(dialog.isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(dialog.progressBar()->value() > 0, 120000);
        QVERIFY(dialog.cancelButton()->isEnabled());
        QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
        // Generous: the runs under way finish, the rest are skipped.
        QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 60000);
        QCOMPARE(done.count(), 1);
        QVERIFY(dialog.result()->cancelled);
        QVERIFY(dialog.result()->runs.size() < size_t(1260));
        QVERIFY(dialog.runButton()->isEnabled());
    }

    void installDocks()
    {
        QMainWindow window;
        window.menuBar()->addMenu(QStringLiteral("&View"));
        doc::EditorDocument document(m_document);
        FloorScene scene(&document);
        PreviewController preview(&document);
        installAnalysisDocks(window, scene, preview);
        auto *plotsDock = window.findChild<QDockWidget *>(QStringLiteral("plotsDock"));
        auto *simulationDock = window.findChild<QDockWidget *>(QStringLiteral("simulationDock"));
        QVERIFY(plotsDock && simulationDock);
        QVERIFY(plotsDock->isHidden() && simulationDock->isHidden()); // until chosen from View
        QCOMPARE(window.dockWidgetArea(plotsDock), Qt::BottomDockWidgetArea);
        window.show();
        plotsDock->toggleViewAction()->trigger();
        simulationDock->toggleViewAction()->trigger();
        QVERIFY(plotsDock->isVisible() && simulationDock->isVisible());
        QCOMPARE(window.tabifiedDockWidgets(plotsDock), QList<QDockWidget *>{simulationDock});
        QStringList menus;
        QMenu *view = nullptr;
        for (QAction *a : window.menuBar()->actions()) {
            menus << a->text();
            if (a->text() == QStringLiteral("&View"))
                view = a->menu();
        }
        QCOMPARE(menus, (QStringList{QStringLiteral("&View"), QStringLiteral("&Simulation")}));
        QVERIFY(view->actions().contains(plotsDock->toggleViewAction()));
        QVERIFY(view->actions().contains(simulationDock->toggleViewAction()));
        QVERIFY(window.findChild<QAction *>(QStringLiteral("experimentAction")));

        // The plots follow the controller's snapshots.
        auto *plots = qobject_cast<PlotsPanel *>(plotsDock->widget());
        QVERIFY(plots);
        Query q = m_snapshot->query;
        q.date = m_pre->date();
        preview.setQuery(q);
        QTRY_VERIFY_WITH_TIMEOUT(preview.current() && preview.current()->hasPlan(), 120000);
        QTRY_COMPARE(int(plots->priorityWidget()->plot().series().size()), 3);
    }

    void experimentScreenshot()
    {
        ExperimentDialog dialog(m_pre);
        dialog.nsEdit()->setText(QStringLiteral("2, 4"));
        dialog.deadlinesEdit()->setText(QStringLiteral("10, 30, 60"));
        dialog.runsBox()->setValue(3);
        QSignalSpy done(&dialog, &ExperimentDialog::experimentFinished);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.start();
        QVERIFY(done.wait(120000));
        QCOMPARE(dialog.table()->rowCount(), 8); // musb, musb-belief, wiw, random × N = 2, 4
        QVERIFY(dialog.grab().save(shot(QStringLiteral("experiment-dialog.png"))));
    }
};

QTEST_MAIN(TestAnalysis)
#include "tst_analysis.moc"
