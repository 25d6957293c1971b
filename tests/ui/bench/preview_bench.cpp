// The search preview's speed (issue 6 "Speed", issue 31): from an edit (or a query change) to the
// updated heatmap and trajectory on screen, on the default home and on the shipped three-floor
// building side by side in one run (targets 50 and 80 ms); scrubbing and playback at 60 fps on
// both. Medians of repeated runs; prints the figures and asserts nothing about time.

#include "benchtiming.h"

#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "homesession.h"
#include "mainwindow.h"
#include "preview/heatmap.h"
#include "preview/previewcontroller.h"
#include "preview/previewoverlay.h"
#include "preview/timebar.h"
#include "tools/abstracttool.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <algorithm>
#include <functional>

using namespace musb;
using namespace musb::ui;
using musb::test::median;
using musb::test::ms;

namespace {

Query query(int k, Seconds minutes)
{
    Query q;
    for (int i = 1; i <= k; ++i)
        q.find.push_back(QStringLiteral("r%1").arg(i, 2, 10, QLatin1Char('0')).toStdString());
    q.date = Date{2024, 3, 4};
    q.start = 13.5 * 3600;
    q.deadline = q.start + minutes * 60;
    return q;
}
const char *homeFile(const QString &home)
{
    return home == QLatin1String("building") ? MUSB_FLOORPLANS "/three-floors.json" : MUSB_FLOORPLANS "/default-home.json";
}

} // namespace

class PreviewBench : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_w;
    PreviewController *preview() const { return m_w->preview(); }
    QString m_home;

    /// Opens "default" (the default home) or "building" (three-floors.json) unless it is open.
    bool useHome(const QString &home)
    {
        if (home == m_home)
            return true;
        if (!m_w->session()->openFile(QString::fromLatin1(homeFile(home))))
            return false;
        m_home = home;
        qInfo("%s: %zu regions on %d level(s), %zu residents", qPrintable(home), m_w->document()->home().regions.size(),
              m_w->document()->home().levelCount(), m_w->document()->home().residents.size());
        return QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 10000);
    }

    /// Time from `change` until the new snapshot is on screen (the canvas and time bar repainted).
    double onScreenAfter(const std::function<void()> &change, SnapshotPtr *out = nullptr)
    {
        QElapsedTimer timer;
        double result = -1;
        auto c = connect(preview(), &PreviewController::snapshotChanged, this, [&](const SnapshotPtr &s) {
            if (s->generation != preview()->generation())
                return;
            m_w->view()->viewport()->repaint();
            m_w->timeBar()->repaint();
            result = ms(timer);
            if (out)
                *out = s;
        });
        timer.start();
        change();
        if (!QTest::qWaitFor([&] { return result >= 0; }, 10000))
            qWarning("no snapshot within 10 s");
        disconnect(c);
        return result;
    }

    /// Median frame time of scrubbing through the whole window (time set, canvas and bar repainted).
    double scrubFrame(int frames)
    {
        const Query &q = preview()->query();
        std::vector<double> times;
        for (int f = 0; f < frames; ++f) {
            QElapsedTimer t;
            t.start();
            preview()->setTime(q.start + (q.deadline - q.start) * f / (frames - 1));
            m_w->view()->viewport()->repaint();
            m_w->timeBar()->repaint();
            times.push_back(ms(t));
        }
        return median(times);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_w = std::make_unique<MainWindow>();
        m_w->setInteractive(false);
        m_w->resize(1600, 1000);
        m_w->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_w.get()));
        QVERIFY(useHome(QStringLiteral("default")));
    }

    void editAndQueryToScreen_data()
    {
        QTest::addColumn<QString>("home");
        QTest::addColumn<int>("k");
        QTest::addColumn<double>("minutes");
        for (const char *home : {"default", "building"}) {
            QTest::addRow("%s K=3, 60 min", home) << QString::fromLatin1(home) << 3 << 60.0;
            QTest::addRow("%s K=5, 60 min", home) << QString::fromLatin1(home) << 5 << 60.0;
            QTest::addRow("%s K=10, 120 min", home) << QString::fromLatin1(home) << 10 << 120.0;
        }
    }

    void editAndQueryToScreen()
    {
        QFETCH(QString, home);
        QFETCH(int, k);
        QFETCH(double, minutes);
        QVERIFY(useHome(home));
        preview()->setQuery(query(k, minutes));
        QVERIFY(QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 10000));
        QVERIFY(preview()->current()->hasPlan());
        doc::EditorDocument *document = m_w->document();
        const int games = document->regionIndex(QStringLiteral("games"));
        std::vector<double> edit, pre, plan, latency, queryChange, queryPlan;
        for (int run = 0; run < 11; ++run) {
            SnapshotPtr s;
            edit.push_back(onScreenAfter([&] {
                musb::Region r = document->home().regions[size_t(games)];
                r.name = "Games room " + std::to_string(run);
                document->undoStack()->push(new doc::ChangeRegion(document, QStringLiteral("bench"), {{games, r}}, {}));
            }, &s));
            pre.push_back(s->pre->milliseconds());
            plan.push_back(s->planMs);
            latency.push_back(s->latencyMs);
            Query q = query(k, minutes - (run % 2) * 5); // a deadline typed in
            queryChange.push_back(onScreenAfter([&] { preview()->setQuery(q); }, &s));
            queryPlan.push_back(s->planMs);
        }
        qInfo("%-24s edit → on screen: median %.1f ms (pre-computation %.1f ms, plan %.1f ms, worker done at %.1f ms; "
              "one edit after a rest: no coalescing pause)",
              QTest::currentDataTag(), median(edit), median(pre), median(plan), median(latency));
        qInfo("%-24s query change → on screen: median %.1f ms (plan %.1f ms; includes the %d ms coalescing)",
              QTest::currentDataTag(), median(queryChange), median(queryPlan), 30);
    }

    void scrubbing_data()
    {
        QTest::addColumn<QString>("home");
        QTest::addColumn<int>("mode");
        for (const char *home : {"default", "building"}) {
            QTest::addRow("%s, reward", home) << QString::fromLatin1(home) << int(HeatMode::Reward);
            QTest::addRow("%s, combined likelihood", home) << QString::fromLatin1(home) << int(HeatMode::Combined);
            QTest::addRow("%s, availability", home) << QString::fromLatin1(home) << int(HeatMode::Availability);
        }
    }

    void scrubbing()
    {
        QFETCH(QString, home);
        QFETCH(int, mode);
        QVERIFY(useHome(home));
        preview()->setQuery(query(5, 60));
        QVERIFY(QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 10000));
        m_w->previewOverlay()->setMode(HeatMode(mode));
        std::vector<double> medians;
        for (int run = 0; run < 5; ++run)
            medians.push_back(scrubFrame(120));
        const double frame = median(medians);
        qInfo("scrubbing (%s): median frame %.2f ms → %.0f fps possible", QTest::currentDataTag(), frame, 1000 / frame);
        m_w->previewOverlay()->setMode(HeatMode::Reward);
    }

    void playback_data()
    {
        QTest::addColumn<QString>("home");
        QTest::newRow("default") << QStringLiteral("default");
        QTest::newRow("building") << QStringLiteral("building");
    }

    void playback()
    {
        QFETCH(QString, home);
        QVERIFY(useHome(home));
        preview()->setQuery(query(5, 60));
        QVERIFY(QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 10000));
        preview()->setTime(preview()->query().start);
        QSignalSpy ticks(preview(), &PreviewController::timeChanged);
        QElapsedTimer t;
        t.start();
        m_w->timeBar()->setPlaying(true);
        QTest::qWait(2000);
        m_w->timeBar()->setPlaying(false);
        qInfo("%s: playback at ×%.0f: %.1f frames/s over %.1f s", qPrintable(home), m_w->timeBar()->speed(), ticks.count() / (ms(t) / 1000),
              ms(t) / 1000);
    }
};

QTEST_MAIN(PreviewBench)
#include "preview_bench.moc"
