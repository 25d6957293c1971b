#include "rendering/simulationimage.h"

#include "rendering/pngimage.h"
#include "rendering/planrenderer.h"

#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <vector>

namespace musb::doc {

namespace {

const QColor kPath(0x1f, 0x5f, 0xbf, 170);
const QColor kStart(0x2e, 0x8b, 0x3e);
const QColor kFound(0xd6, 0x27, 0x28);

QString hhmm(Seconds t)
{
    const int minutes = int(std::lround(t / 60));
    return QStringLiteral("%1:%2").arg(minutes / 60, 2, 10, QLatin1Char('0')).arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

SimulationImage::SimulationImage(const Home &home, const Floor &floor, const SimulationResult &result)
    : m_home(home)
    , m_floor(floor)
    , m_result(result)
{}

QSizeF SimulationImage::sceneSize() const
{
    PlanRenderer floorOnly;
    floorOnly.setHome(m_home, m_floor);
    return floorOnly.sceneSize();
}

void SimulationImage::paint(QPainter &p, const QRectF &target) const
{
    PlanRenderer floorOnly;
    floorOnly.setHome(m_home, m_floor);
    floorOnly.setTitle(m_title);
    floorOnly.paint(p, target);
    const QTransform world = floorOnly.worldTransform(target);
    const qreal unit = target.width() / PlanRenderer::kSceneWidth; // scene units → device

    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    QPainterPath path;
    for (size_t i = 0; i < m_result.robotPath.size(); ++i) {
        const QPointF q = world.map(QPointF(m_result.robotPath[i].x(), m_result.robotPath[i].y()));
        i == 0 ? path.moveTo(q) : path.lineTo(q);
    }
    p.setPen(QPen(kPath, 3 * unit, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);

    const Point start = m_floor.rep(m_result.query.from);
    p.setPen(QPen(Qt::white, 2 * unit));
    p.setBrush(kStart);
    p.drawEllipse(world.map(QPointF(start.x(), start.y())), 9 * unit, 9 * unit);

    QFont font;
    font.setPixelSize(int(std::lround(15 * unit)));
    font.setBold(true);
    p.setFont(font);
    const QFontMetricsF metrics(font);
    std::vector<QRectF> labels; // placed so far: a label moves down until it overlaps none
    for (const SimFound &f : m_result.found) {
        const QPointF q = world.map(QPointF(f.position.x(), f.position.y()));
        p.setPen(QPen(Qt::white, 2 * unit));
        p.setBrush(kFound);
        p.drawEllipse(q, 7 * unit, 7 * unit);
        const QString label = QString::fromStdString(m_home.residents[size_t(f.resident)].id) + u' ' + hhmm(f.time);
        QRectF box(q + QPointF(10 * unit, -metrics.height()), QSizeF(metrics.horizontalAdvance(label) + 6 * unit, metrics.height()));
        for (int tries = 0; tries < 12 && std::any_of(labels.begin(), labels.end(), [&](const QRectF &r) { return r.intersects(box); }); ++tries)
            box.translate(0, metrics.height());
        labels.push_back(box);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 210));
        p.drawRect(box);
        p.setPen(kFound.darker(130));
        p.drawText(box, Qt::AlignCenter, label);
    }
    p.restore();
}

bool SimulationImage::writePng(const QString &path, QString *error) const
{
    const QSizeF scene = sceneSize();
    return writePngImage(pixelSize(scene), [&](QPainter &p, const QRectF &) { paint(p, QRectF(QPointF(0, 0), scene)); },
                         path, error);
}

} // namespace musb::doc
