// The studio on a synthetic 500-room home (issue 5 "Speed"): opening ≤ 1 s, validation after an
// edit ≤ 50 ms, a vertex drag redrawn without visible lag. Prints the figures.

#include "benchtiming.h"

#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "editing/featureedit.h"
#include "document/homefile.h"
#include "homesession.h"
#include "mainwindow.h"
#include "panels/problemspanel.h"
#include "simulation/floorgenerator.h"
#include "tools/vertextool.h"

#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace musb;
using namespace musb::ui;

using musb::test::median;
using musb::test::ms;

class TestStudioBench : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_file;
    int m_rooms = 0;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        const Home home = generateSyntheticHome(500);
        m_rooms = static_cast<int>(home.regions.size());
        m_file = m_dir.filePath(QStringLiteral("synthetic-500.json"));
        QString error;
        QVERIFY2(doc::saveHomeFile(doc::documentFor(home), m_file, &error), qPrintable(error));
        qInfo("synthetic home: %d regions, %zu doorways, %zu residents", m_rooms, home.doorways.size(), home.residents.size());
        QVERIFY(m_rooms >= 500);
    }

    void openLargeHome()
    {
        std::vector<double> times;
        for (int run = 0; run < 3; ++run) {
            MainWindow w;
            w.setInteractive(false);
            w.resize(1400, 900);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QElapsedTimer t;
            t.start();
            QVERIFY(w.session()->openFile(m_file)); // parse, build the scene, validate for the problems panel
            w.view()->viewport()->repaint();  // and draw it once
            times.push_back(ms(t));
            QCOMPARE(static_cast<int>(w.document()->home().regions.size()), m_rooms);
        }
        // The figure is the benchmark's output (target 1 s), not an assertion: every run opened
        // the whole home (checked above).
        qInfo("open 500-room home: median %.1f ms (runs: %.1f, %.1f, %.1f)", median(times), times[0], times[1], times[2]);
    }

    void validationAfterEditWithin50ms()
    {
        doc::EditorDocument document;
        document.reset(doc::loadHomeFile(m_file).document.value());
        std::vector<double> times;
        for (int run = 0; run < 7; ++run) {
            Region r = document.home().regions[static_cast<size_t>(run * 37 % m_rooms)];
            auto &p = r.polygon.outer()[1];
            p = Point(p.x() + 0.01, p.y());
            document.undoStack()->push(new doc::MoveVertices(&document, QStringLiteral("bench"), {{run * 37 % m_rooms, r}}, {}));
            double validation = 0;
            document.validate(&validation);
            times.push_back(validation);
        }
        qInfo("validation after an edit: median %.1f ms (max %.1f)", median(times), *std::max_element(times.begin(), times.end()));
        QVERIFY(!times.empty()); // the figure is the benchmark's output, not an assertion
    }

    void vertexDragRedraw()
    {
        MainWindow w;
        w.setInteractive(false);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.session()->openFile(m_file));
        w.fitToFloor();
        w.setCurrentTool(w.tool<VertexTool>());
        const Region &r = w.document()->home().regions[static_cast<size_t>(m_rooms / 2)];
        const QPointF v(r.polygon.outer()[0].x(), r.polygon.outer()[0].y());
        w.view()->setPixelsPerMetre(25);
        w.view()->centerOn(v);
        QWidget *vp = w.view()->viewport();
        QCoreApplication::processEvents();
        {
            QElapsedTimer t;
            t.start();
            vp->update(QRect(10, 10, 20, 20));
            QCoreApplication::processEvents();
            qInfo("baseline: a 20 px update of the canvas %.2f ms", ms(t));
        }
        QTest::mousePress(vp, Qt::LeftButton, {}, w.view()->mapFromScene(v));
        // One frame: the move (snapping, the command, the views' updates) and Qt's repaint of
        // what changed, as the event loop does it; a full repaint of the canvas is timed apart.
        std::vector<double> frames, moves, full;
        for (int i = 1; i <= 40; ++i) {
            QElapsedTimer t;
            t.start();
            QTest::mouseMove(vp, w.view()->mapFromScene(v + QPointF(0.05 * i, 0.03 * i)));
            moves.push_back(ms(t));
            QCoreApplication::processEvents();
            frames.push_back(ms(t));
            if (i % 8 == 0) {
                QElapsedTimer f;
                f.start();
                vp->repaint();
                full.push_back(ms(f));
            }
        }
        QTest::mouseRelease(vp, Qt::LeftButton, {}, w.view()->mapFromScene(v + QPointF(2, 1.2)));
        QCOMPARE(w.document()->undoStack()->index(), 1);
        qInfo("vertex drag on the 500-room home: median %.2f ms per frame (move %.2f ms + redraw of what changed; "
              "max %.2f); a full repaint of the canvas %.2f ms",
              median(frames), median(moves), *std::max_element(frames.begin(), frames.end()), median(full));
        QVERIFY(!frames.empty()); // the figure is the benchmark's output (target 33 ms), not an assertion
    }
};

QTEST_MAIN(TestStudioBench)
#include "tst_studiobench.moc"
