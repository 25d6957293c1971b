// The time plot painter (Fig. 2): round time ticks, values between points, pixels where the
// series and the cursor must be; the weights of Eq. 11 summing to 1 at every sample; the priority
// plot carrying Plan::priority step by step.

#include "rendering/analysisplots.h"
#include "document/homefile.h"
#include "rendering/timeplot.h"
#include "planning/planner.h"

#include <QDir>
#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <memory>

using musb::doc::TimePlot;
using musb::doc::TimeSeries;

Q_DECLARE_METATYPE(std::vector<double>)

namespace {

constexpr double kHour = 3600;

double hm(int h, int m) { return h * kHour + m * 60; }

} // namespace

class TestTimePlot : public QObject
{
    Q_OBJECT

    musb::Home m_home;
    std::unique_ptr<musb::Precomputation> m_pre;
    musb::Query m_query;

private slots:
    void initTestCase()
    {
        musb::doc::LoadResult loaded = musb::doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
        QVERIFY(loaded.ok());
        m_home = loaded.document->home;
        m_pre = std::make_unique<musb::Precomputation>(m_home, *musb::Date::parse("2024-05-06"));
        m_query.find = {"r01", "r02", "r03"};
        m_query.start = hm(13, 30);
        m_query.deadline = hm(14, 30);
        m_query.from = m_home.robotStartRegion;
        m_query.seen = {{"r01", m_home.residents[0].room, hm(13, 25)}};
    }

    void timeTicks_data()
    {
        QTest::addColumn<double>("from");
        QTest::addColumn<double>("to");
        QTest::addColumn<int>("maxTicks");
        QTest::addColumn<std::vector<double>>("expected");
        QTest::newRow("hour, 7 ticks: every 10 min")
            << hm(13, 30) << hm(14, 30) << 7
            << std::vector<double>{hm(13, 30), hm(13, 40), hm(13, 50), hm(14, 0), hm(14, 10), hm(14, 20), hm(14, 30)};
        QTest::newRow("hour, 6 ticks: every 15 min")
            << hm(13, 30) << hm(14, 30) << 6
            << std::vector<double>{hm(13, 30), hm(13, 45), hm(14, 0), hm(14, 15), hm(14, 30)};
        QTest::newRow("odd start: whole half hours")
            << hm(13, 35) << hm(15, 35) << 5 << std::vector<double>{hm(14, 0), hm(14, 30), hm(15, 0), hm(15, 30)};
        QTest::newRow("whole day: every 3 h")
            << 0.0 << 24 * kHour << 10
            << std::vector<double>{0, 3 * kHour, 6 * kHour, 9 * kHour, 12 * kHour, 15 * kHour, 18 * kHour, 21 * kHour, 24 * kHour};
    }

    void timeTicks()
    {
        QFETCH(double, from);
        QFETCH(double, to);
        QFETCH(int, maxTicks);
        QFETCH(std::vector<double>, expected);
        QCOMPARE(TimePlot::timeTicks(from, to, maxTicks), expected);
    }

    void clockText()
    {
        QCOMPARE(TimePlot::clockText(hm(9, 5)), QStringLiteral("09:05"));
        QCOMPARE(TimePlot::clockText(hm(16, 0)), QStringLiteral("16:00"));
    }

    void valueAt()
    {
        TimeSeries line;
        line.points = {{100, 0.0}, {200, 1.0}};
        QCOMPARE(*line.valueAt(150), 0.5);
        QVERIFY(!line.valueAt(99).has_value());
        TimeSeries steps = line;
        steps.steps = true;
        QCOMPARE(*steps.valueAt(150), 0.0);
        QCOMPARE(*steps.valueAt(200), 1.0);
    }

    void pixels()
    {
        TimePlot plot;
        plot.setTitle(QStringLiteral("test"));
        plot.setTimeRange(hm(13, 0), hm(14, 0));
        TimeSeries s;
        s.name = QStringLiteral("half");
        s.colour = QColor(0, 0, 255);
        s.points = {{hm(13, 0), 0.5}, {hm(14, 0), 0.5}};
        plot.addSeries(s);
        plot.setCursor(hm(13, 15));
        const QRectF target(0, 0, 800, 400);
        QImage image(target.size().toSize(), QImage::Format_RGB32);
        QPainter p(&image);
        plot.paint(p, target);
        p.end();

        const QRectF area = plot.plotArea(target);
        QVERIFY(area.width() > 600 && area.height() > 200);
        // The line at 0.5 runs at half of 1.04 (the 4 % headroom above 1), at 13:45 (away from the cursor).
        const QPoint onLine = plot.map(target, hm(13, 45), 0.5).toPoint();
        QCOMPARE(onLine.y(), qRound(area.bottom() - area.height() * 0.5 / 1.04));
        const QColor line = image.pixelColor(onLine);
        QVERIFY2(line.blue() > 200 && line.red() < 80, qPrintable(line.name()));
        // The cursor: red, a quarter of the way along, well above the line.
        const QPoint onCursor = plot.map(target, hm(13, 15), 0.8).toPoint();
        QCOMPARE(onCursor.x(), qRound(area.left() + area.width() / 4));
        const QColor cursor = image.pixelColor(onCursor);
        QVERIFY2(cursor.red() > 150 && cursor.green() < 80, qPrintable(cursor.name()));
        // Empty plot space is white; timeAt inverts map.
        QCOMPARE(image.pixelColor(plot.map(target, hm(13, 52), 0.25).toPoint()), QColor(Qt::white));
        QVERIFY(std::abs(plot.timeAt(target, onLine.x()) - hm(13, 45)) < 10);
    }

    // Issue 15, item 8: a title wider than a narrow dock wraps; every word of it is painted
    // inside the widget and above the plot, none cut at the right edge.
    void longTitleWrapsInsteadOfClipping()
    {
        TimePlot plot;
        plot.setTitle(QStringLiteral("Weights of the four likelihoods of Alice Baker (w_k(t), Eq. 10–11) over the search"));
        plot.setTimeRange(hm(13, 0), hm(14, 0));
        plot.setFontPixelSize(13);
        const QRectF narrow(0, 0, 320, 300), wide(0, 0, 1600, 300);
        QVERIFY(plot.titleHeight(narrow) > 1.5 * plot.titleHeight(wide)); // two lines or more
        QVERIFY(plot.plotArea(narrow).top() > plot.titleHeight(narrow));
        // Paint it and look at the right margin of the title band: nothing is drawn over the edge.
        QImage image(narrow.size().toSize(), QImage::Format_RGB32);
        QPainter p(&image);
        plot.paint(p, narrow);
        p.end();
        int inkLeft = 0, inkEdge = 0;
        for (int y = 0; y < int(plot.titleHeight(narrow)); ++y) {
            for (int x = 0; x < 40; ++x)
                inkLeft += image.pixelColor(x, y).lightness() < 128;
            for (int x = image.width() - 4; x < image.width(); ++x)
                inkEdge += image.pixelColor(x, y).lightness() < 128;
        }
        QVERIFY(inkLeft > 0);
        QCOMPARE(inkEdge, 0);
    }

    void weightsSumToOne()
    {
        const TimePlot plot = musb::doc::weightsPlot(*m_pre, 0, m_query, 30);
        QCOMPARE(plot.series().size(), size_t(4));
        const size_t samples = size_t((m_query.deadline - m_query.start) / 30) + 1;
        bool lastKnownSeen = false;
        for (const TimeSeries &s : plot.series())
            QCOMPARE(s.points.size(), samples);
        for (size_t i = 0; i < samples; ++i) {
            double sum = 0;
            for (const TimeSeries &s : plot.series()) {
                QCOMPARE(s.points[i].x(), m_query.start + 30.0 * double(i));
                QVERIFY(s.points[i].y() >= 0 && s.points[i].y() <= 1);
                sum += s.points[i].y();
            }
            QVERIFY2(std::abs(sum - 1) < 1e-9, qPrintable(QString::number(sum, 'g', 17)));
            lastKnownSeen = lastKnownSeen || plot.series()[1].points[i].y() > 1e-6;
        }
        QVERIFY(lastKnownSeen); // the detection at 13:25 gives L_lkr a say
    }

    void priorityIsThePlans()
    {
        musb::Planner planner(*m_pre);
        const musb::Plan plan = planner.plan(m_query);
        const TimePlot plot = musb::doc::priorityPlot(plan, m_home);
        QCOMPARE(int(plot.series().size()), 3);
        QCOMPARE(plot.timeFrom(), m_query.start);
        QCOMPARE(plot.timeTo(), m_query.deadline);
        for (int q = 0; q < 3; ++q) {
            const TimeSeries &s = plot.series()[size_t(q)];
            QVERIFY(s.steps);
            QCOMPARE(int(s.points.size()), plan.steps + 1);
            QVERIFY(s.name.contains(QString::fromStdString(m_home.residents[size_t(q)].name)));
            for (int i = 0; i < plan.steps; ++i) {
                QCOMPARE(s.points[size_t(i)].x(), m_query.start + i * plan.dt);
                QCOMPARE(s.points[size_t(i)].y(), plan.priority(q, i));
                QCOMPARE(*s.valueAt(m_query.start + i * plan.dt + 1), plan.priority(q, i));
            }
        }
        // Eq. 15 read off the plot: Σ_p π_p β_p = 1 wherever someone queried is available.
        for (int i = 0; i < plan.steps; ++i) {
            double sum = 0, available = 0;
            for (int q = 0; q < 3; ++q) {
                sum += plot.series()[size_t(q)].points[size_t(i)].y() * plan.availability(q, i);
                available += plan.availability(q, i);
            }
            if (available > 0)
                QVERIFY(std::abs(sum - 1) < 1e-9);
        }
        QDir().mkpath(QStringLiteral(MUSB_BINARY_DIR "/shots"));
        TimePlot shown = plot;
        shown.setCursor(m_query.start + 20 * 60);
        QVERIFY(shown.writePng(QStringLiteral(MUSB_BINARY_DIR "/shots/timeplot-priority.png")));
        TimePlot weights = musb::doc::weightsPlot(*m_pre, 0, m_query, 30);
        weights.setCursor(m_query.start + 20 * 60);
        QVERIFY(weights.writePng(QStringLiteral(MUSB_BINARY_DIR "/shots/timeplot-weights.png")));
    }
};

QTEST_MAIN(TestTimePlot)
#include "tst_timeplot.moc"
