// Exports are what is on screen (issue 15, item 3): for every heatmap mode the exported image's
// title and legend name that mode (and its resident), and its rooms are coloured by the values
// the canvas shows, not by the search reward.

#include "../studiotestsupport.h"
#include "document/plansequence.h"
#include "editing/editordocument.h"
#include "preview/heatmap.h"
#include "preview/previewcontroller.h"
#include "preview/previewexport.h"

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QTest>

#include <algorithm>

using namespace musb;
using namespace musb::ui;

Q_DECLARE_METATYPE(musb::ui::HeatMode)

namespace {

/// Every piece of text the SVG draws, joined by spaces (word-wrapped lines come back together).
QString svgText(const QString &path)
{
    return test::svgTexts(path).join(u' ');
}

} // namespace

class TestPreviewExport : public QObject
{
    Q_OBJECT

    std::unique_ptr<doc::EditorDocument> m_doc;
    std::unique_ptr<PreviewController> m_preview;
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        m_doc = musb::test::defaultHomeDocument();
        QVERIFY(m_doc);
        m_preview = std::make_unique<PreviewController>(m_doc.get());
        Query q;
        q.find = {"r04", "r01", "r09"};
        q.date = Date{2024, 3, 4};
        q.start = 13.5 * 3600;
        q.deadline = q.start + 45 * 60;
        m_preview->setQuery(q);
        QVERIFY(QTest::qWaitFor([&] { return !m_preview->isPlanning(); }, 20000));
        QVERIFY(m_preview->current() && m_preview->current()->hasPlan());
        m_preview->setTime(q.start + 14 * 60);
    }

    void titleAndLegendFollowTheMode_data()
    {
        QTest::addColumn<HeatMode>("mode");
        QTest::addColumn<int>("resident");
        QTest::newRow("reward") << HeatMode::Reward << -1;
        QTest::newRow("combined, first to find") << HeatMode::Combined << -1;
        QTest::newRow("combined, r09") << HeatMode::Combined << 8;
        QTest::newRow("schedule") << HeatMode::Schedule << 8;
        QTest::newRow("last known") << HeatMode::LastKnown << 0;
        QTest::newRow("learned") << HeatMode::Learned << 0;
        QTest::newRow("environment") << HeatMode::Environment << 3;
        QTest::newRow("availability") << HeatMode::Availability << -1;
    }

    void titleAndLegendFollowTheMode()
    {
        QFETCH(HeatMode, mode);
        QFETCH(int, resident);
        const PreviewSnapshot &s = *m_preview->current();
        const HeatValues heat = Heatmap::evaluate(s, mode, resident, m_preview->time());
        QVERIFY(!heat.values.empty());
        if (Heatmap::needsResident(mode)) {
            const Resident &r = s.pre->home().residents[size_t(resident >= 0 ? resident : 3)]; // r04 is first
            QVERIFY2(heat.title.contains(QString::fromStdString(r.name)), qPrintable(heat.title));
        }
        for (const QString &symbol : {QStringLiteral("L_s"), QStringLiteral("L_lkr"), QStringLiteral("L_l"), QStringLiteral("L_env")})
            QVERIFY2(!heat.title.contains(symbol), qPrintable(heat.title)); // in words (item 8)

        const QString svg = m_dir.filePath(QStringLiteral("export.svg"));
        QString error;
        QVERIFY2(PreviewExport::write(s, m_preview->time(), svg, doc::ImageFormat::Svg, &error, &heat), qPrintable(error));
        const QString text = svgText(svg);
        QVERIFY(!text.isEmpty());
        if (mode == HeatMode::Reward) {
            QVERIFY2(text.contains(QLatin1String("search reward")), qPrintable(text));
        } else {
            QVERIFY2(text.contains(heat.title.simplified()), qPrintable(heat.title + u'\n' + text));
            QVERIFY2(text.contains(heat.unit.simplified()), qPrintable(heat.unit + u'\n' + text));
            QVERIFY2(!text.contains(QLatin1String("search reward")), qPrintable(text));
            QVERIFY2(!text.contains(QLatin1String("reward at")), qPrintable(text));
        }

        // The colours are the mode's: the room with the highest and the one with the lowest value
        // are painted in their heat colours (sampled near their corners, away from labels and path).
        doc::PlanRenderer renderer;
        PreviewExport::setUp(renderer, s, m_preview->time(), &heat);
        QImage image(1600, 1400, QImage::Format_RGB32);
        image.fill(Qt::white);
        {
            QPainter p(&image);
            renderer.paint(p, QRectF(QPointF(0, 0), image.size()));
        }
        const QTransform world = renderer.worldTransform(QRectF(QPointF(0, 0), image.size()));
        const auto [lo, hi] = std::minmax_element(heat.values.begin(), heat.values.end());
        for (auto it : {lo, hi}) {
            const RegionIndex r = RegionIndex(it - heat.values.begin());
            const QColor want = doc::PlanRenderer::heatColour(*it, heat.max);
            const auto &ring = s.pre->floor().polygon(r).outer();
            const Point c = s.pre->floor().rep(r);
            int matches = 0;
            for (const Point &v : ring) {
                const QPoint at = world.map(QPointF(v.x() + 0.2 * (c.x() - v.x()), v.y() + 0.2 * (c.y() - v.y()))).toPoint();
                const QColor got = image.pixelColor(at);
                if (std::abs(got.red() - want.red()) + std::abs(got.green() - want.green()) + std::abs(got.blue() - want.blue()) <= 6)
                    ++matches;
            }
            QVERIFY2(matches > 0, qPrintable(QString::fromStdString(s.pre->floor().regionId(r)) + u' ' + want.name()));
        }
    }

    // The exported timeline names the room of its longest bar as the floor does, not by its id.
    void timelineNamesTheRooms()
    {
        const PreviewSnapshot &s = *m_preview->current();
        QVERIFY(s.hasPlan());
        const std::vector<doc::PlanSequence> sequences = doc::planSequences(*s.plan);
        const auto longest = std::max_element(sequences.begin(), sequences.end(), [](const auto &a, const auto &b) {
            return (a.kind == ActionKind::Drive ? 0 : a.end - a.start) < (b.kind == ActionKind::Drive ? 0 : b.end - b.start);
        });
        QVERIFY(longest != sequences.end() && longest->kind != ActionKind::Drive);
        const Region &region = s.pre->home().regions[size_t(longest->region)];
        const QString svg = m_dir.filePath(QStringLiteral("timeline.svg"));
        QVERIFY(PreviewExport::write(s, m_preview->time(), svg, doc::ImageFormat::Svg));
        const QStringList texts = test::svgTexts(svg);
        QVERIFY2(texts.contains(QString::fromStdString(region.name)), qPrintable(texts.join(u'|')));
    }

    // The printed page goes through the same set-up: one function decides what is drawn.
    void rewardIsTheDefaultWithoutHeat()
    {
        const PreviewSnapshot &s = *m_preview->current();
        const QString svg = m_dir.filePath(QStringLiteral("plain.svg"));
        QVERIFY(PreviewExport::write(s, m_preview->time(), svg, doc::ImageFormat::Svg));
        QVERIFY(svgText(svg).contains(QLatin1String("search reward")));
    }
};

QTEST_MAIN(TestPreviewExport)
#include "tst_previewexport.moc"
