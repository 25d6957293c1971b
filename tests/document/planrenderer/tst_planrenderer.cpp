// The plan renderer over the default home: a real picture (not blank), the heatmap's order (the
// most rewarding region is painted redder than the least), the floor alone, and the file formats.

#include "document/homefile.h"
#include "rendering/experimentchart.h"
#include "rendering/planrenderer.h"
#include "planning/planner.h"
#include "simulation/daysexperiment.h"
#include "simulation/strategy.h"

#include <QFile>
#include <QHash>
#include <QImage>
#include <QLocale>
#include <QPainter>
#include <QPolygonF>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>

using musb::doc::PlanRenderer;

class TestPlanRenderer : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void sceneSize();
    void notBlank();
    void heatmapOrder_data();
    void heatmapOrder();
    void floorOnly();
    void files();
    void scaleNumbersAreTheLocales();
    void strategyColoursApart();

private:
    QImage render(const PlanRenderer &renderer) const;
    /// The most frequent colour of the pixels inside region r (labels and the path are minorities).
    QRgb modalColour(const QImage &image, const PlanRenderer &renderer, int r) const;

    musb::Home m_home;
    std::unique_ptr<musb::Precomputation> m_pre;
    musb::Plan m_plan;
};

namespace {

int redness(QRgb c) { return qRed(c) - (qGreen(c) + qBlue(c)) / 2; }

} // namespace

void TestPlanRenderer::initTestCase()
{
    musb::doc::LoadResult loaded = musb::doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    QVERIFY(loaded.ok());
    m_home = loaded.document->home;
    const musb::Date date = *musb::Date::parse("2024-05-06");
    m_pre = std::make_unique<musb::Precomputation>(m_home, date);
    musb::Query query;
    for (size_t i = 0; i < 3; ++i)
        query.find.push_back(m_home.residents[i].id);
    query.start = 13.5 * 3600;
    query.deadline = 14.5 * 3600;
    query.date = date;
    musb::Planner planner(*m_pre);
    m_plan = planner.plan(query);
    QVERIFY(m_plan.steps > 0);
}

QImage TestPlanRenderer::render(const PlanRenderer &renderer) const
{
    const QSizeF size = renderer.sceneSize();
    QImage image(size.toSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    renderer.paint(p, QRectF(QPointF(0, 0), size));
    return image;
}

QRgb TestPlanRenderer::modalColour(const QImage &image, const PlanRenderer &renderer, int r) const
{
    const QTransform t = renderer.worldTransform(QRectF(QPointF(0, 0), QSizeF(image.size())));
    QPolygonF polygon;
    for (const musb::Point &pt : m_pre->floor().polygon(r).outer())
        polygon << t.map(QPointF(pt.x(), pt.y()));
    const QRect box = polygon.boundingRect().toAlignedRect() & image.rect();
    QHash<QRgb, int> counts;
    for (int y = box.top(); y <= box.bottom(); ++y)
        for (int x = box.left(); x <= box.right(); ++x)
            if (polygon.containsPoint(QPointF(x + 0.5, y + 0.5), Qt::OddEvenFill))
                ++counts[image.pixel(x, y)];
    QRgb best = 0;
    int most = -1;
    for (auto it = counts.cbegin(); it != counts.cend(); ++it)
        if (it.value() > most) {
            most = it.value();
            best = it.key();
        }
    return best;
}

void TestPlanRenderer::sceneSize()
{
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    renderer.setPlan(&m_plan);
    const QSizeF size = renderer.sceneSize();
    QCOMPARE(size.width(), 1600.0);
    QVERIFY(size.height() > 400 && size.height() < 2400);
}

void TestPlanRenderer::notBlank()
{
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    renderer.setPlan(&m_plan);
    const QImage image = render(renderer);
    QSet<QRgb> colours;
    int white = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            colours.insert(image.pixel(x, y));
            white += image.pixel(x, y) == qRgb(255, 255, 255) ? 1 : 0;
        }
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
    QVERIFY(white < image.width() * image.height() * 9 / 10);
}

void TestPlanRenderer::heatmapOrder_data()
{
    QTest::addColumn<double>("minutes");
    QTest::newRow("start") << 0.0;
    QTest::newRow("after 20 min") << 20.0;
    QTest::newRow("after 50 min") << 50.0;
}

void TestPlanRenderer::heatmapOrder()
{
    QFETCH(double, minutes);
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    renderer.setPlan(&m_plan);
    renderer.setTime(m_plan.query.start + minutes * 60);
    const std::vector<musb::Real> heat = renderer.heat();
    QCOMPARE(heat.size(), m_home.regions.size());
    // heat is r(R,t)/A(R): check it against the plan's region likelihood at that step.
    const int step = int(minutes * 60 / m_plan.dt);
    for (int r = 0; r < m_pre->floor().regionCount(); ++r)
        QVERIFY(std::abs(heat[size_t(r)] - m_plan.regionLikelihood(step, r) / m_pre->floor().area(r)) <= 1e-12);
    const int hottest = int(std::max_element(heat.begin(), heat.end()) - heat.begin());
    const int coldest = int(std::min_element(heat.begin(), heat.end()) - heat.begin());
    QVERIFY(heat[size_t(hottest)] > heat[size_t(coldest)]);
    const QImage image = render(renderer);
    const QRgb hot = modalColour(image, renderer, hottest);
    const QRgb cold = modalColour(image, renderer, coldest);
    QVERIFY2(redness(hot) > redness(cold) + 60,
             qPrintable(QStringLiteral("hot %1 cold %2").arg(hot, 8, 16).arg(cold, 8, 16)));
    QVERIFY(qRed(hot) > 150); // red, not dark: white → red as Fig. 1
    QVERIFY(redness(cold) < 40); // near white
}

void TestPlanRenderer::floorOnly()
{
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    QVERIFY(renderer.heat().empty());
    const QImage image = render(renderer);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            colours.insert(image.pixel(x, y));
    QVERIFY(colours.size() > 10); // outlines, fill, labels
}

void TestPlanRenderer::files()
{
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    renderer.setPlan(&m_plan);
    QTemporaryDir dir;
    QString error;
    QVERIFY(musb::doc::writePlanImage(renderer, dir.filePath("p.png"), musb::doc::ImageFormat::Png, &error));
    QVERIFY(musb::doc::writePlanImage(renderer, dir.filePath("p.svg"), musb::doc::ImageFormat::Svg, &error));
    QVERIFY(musb::doc::writePlanImage(renderer, dir.filePath("p.pdf"), musb::doc::ImageFormat::Pdf, &error));
    QCOMPARE(QImage(dir.filePath("p.png")).width(), 1600);
    QFile svg(dir.filePath("p.svg")), pdf(dir.filePath("p.pdf"));
    QVERIFY(svg.open(QIODevice::ReadOnly) && svg.readAll().contains("<svg"));
    QVERIFY(pdf.open(QIODevice::ReadOnly) && pdf.read(5) == "%PDF-");
    error.clear();
    QVERIFY(!musb::doc::writePlanImage(renderer, "/nonexistent/p.svg", musb::doc::ImageFormat::Svg, &error));
    QVERIFY(!error.isEmpty());
}

void TestPlanRenderer::scaleNumbersAreTheLocales()
{
    // The colour scale's numbers in the default locale's form: the German studio's "0,011", and
    // musb's "0.011" (it makes the C locale the default).
    PlanRenderer renderer;
    renderer.setHome(m_home, m_pre->floor());
    renderer.setPlan(&m_plan);
    const auto scaleTexts = [&](const QLocale &locale) {
        const QLocale before;
        QLocale::setDefault(locale);
        QTemporaryDir dir;
        QString error;
        const bool written = musb::doc::writePlanImage(renderer, dir.filePath("p.svg"), musb::doc::ImageFormat::Svg, &error);
        QLocale::setDefault(before);
        QFile svg(dir.filePath("p.svg"));
        if (!written || !svg.open(QIODevice::ReadOnly))
            return QStringList{error};
        static const QRegularExpression number(QStringLiteral(">\\s*(0[.,][0-9]+)\\s*<"));
        QStringList found;
        for (auto it = number.globalMatch(QString::fromUtf8(svg.readAll())); it.hasNext();)
            found << it.next().captured(1);
        return found;
    };
    const QStringList german = scaleTexts(QLocale(QLocale::German, QLocale::Germany));
    const QStringList c = scaleTexts(QLocale::c());
    QVERIFY2(german.size() >= 3, qPrintable(german.join(u' ')));
    QCOMPARE(german.size(), c.size());
    for (qsizetype i = 0; i < german.size(); ++i) {
        QVERIFY2(german[i].contains(u',') && !german[i].contains(u'.'), qPrintable(german[i]));
        QCOMPARE(QString(german[i]).replace(u',', u'.'), c[i]);
    }
}

// Painting text needs a QGuiApplication (fonts); QT_QPA_PLATFORM=offscreen is set by musb_add_test.
void TestPlanRenderer::strategyColoursApart()
{
    // Every strategy a chart may draw has its own colour, far enough from every other one's to
    // tell the lines apart (musb-belief once drew in a green next to random's).
    const std::vector<std::string> names = musb::planners::names();
    QVERIFY(names.size() >= 6);
    for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = 0; j < i; ++j) {
            const QColor a = musb::doc::ExperimentChart::strategyColour(names[i]);
            const QColor b = musb::doc::ExperimentChart::strategyColour(names[j]);
            const double distance = std::hypot(a.red() - b.red(), a.green() - b.green(), a.blue() - b.blue());
            QVERIFY2(distance >= 80, qPrintable(QStringLiteral("%1 and %2: %3 apart")
                                                     .arg(QString::fromStdString(names[i]), QString::fromStdString(names[j]))
                                                     .arg(distance)));
        }
    // A learner's learning run of the many-days experiment is in its learner's colour, in the
    // dialog's table as on the chart (where it is the solid line beside the dashed one).
    for (const std::string &name : names)
        QCOMPARE(musb::doc::ExperimentChart::strategyColour(musb::learnedName(name)),
                 musb::doc::ExperimentChart::strategyColour(name));
}

QTEST_MAIN(TestPlanRenderer)
#include "tst_planrenderer.moc"
