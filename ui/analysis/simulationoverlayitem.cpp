#include "simulationoverlayitem.h"

#include "rendering/painting.h"
#include "model/floor.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace musb::ui {

namespace {

constexpr qreal kResidentRadius = 0.3; // metres
constexpr qreal kRobotRadius = 0.4;
const QColor kRobot(0x1f, 0x4f, 0xd0);

} // namespace

SimulationOverlayItem::SimulationOverlayItem(QGraphicsItem *parent)
    : QGraphicsObject(parent)
{
    setZValue(40); // above the rooms, doorways and the preview's heatmap
    setAcceptedMouseButtons(Qt::NoButton);
}

void SimulationOverlayItem::setRun(std::shared_ptr<const SimulationRun> run)
{
    prepareGeometryChange();
    m_run = std::move(run);
    m_trail.clear();
    m_trailLevel.clear();
    m_bounds = {};
    if (m_run) {
        for (const TraceFrame &f : m_run->result.trace) {
            m_trail << doc::qtPoint(f.robot);
            m_trailLevel.push_back(f.robotRegion >= 0 ? m_run->floor().level(f.robotRegion) : -1);
        }
        for (const Region &r : m_run->home().regions)
            for (const Point &p : r.polygon.outer())
                m_bounds |= QRectF(doc::qtPoint(p), QSizeF(0.01, 0.01));
        m_bounds.adjust(-4, -4, 4, 4); // the sensing disc and the labels reach past the walls
        m_time = m_run->result.query.start;
    }
    update();
}

void SimulationOverlayItem::setTime(Seconds t)
{
    m_time = t;
    update();
}

void SimulationOverlayItem::setLevel(int level)
{
    m_level = level;
    update();
}

bool SimulationOverlayItem::onLevel(RegionIndex region) const
{
    if (region < 0)
        return m_run && m_run->floor().levelCount() == 1;
    return m_run && m_run->floor().level(region) == m_level;
}

bool SimulationOverlayItem::robotShown() const
{
    const TraceFrame *f = frame();
    return f && onLevel(f->robotRegion);
}

const TraceFrame *SimulationOverlayItem::frame() const
{
    return m_run ? m_run->frameAt(m_time) : nullptr;
}

QPointF SimulationOverlayItem::robotPosition() const
{
    const TraceFrame *f = frame();
    return f ? doc::qtPoint(f->robot) : QPointF();
}

SimulationOverlayItem::Status SimulationOverlayItem::status(int resident) const
{
    if (!m_run)
        return Status::NotQueried;
    const SimulationResult &r = m_run->result;
    if (std::find(r.query.residents.begin(), r.query.residents.end(), resident) == r.query.residents.end())
        return Status::NotQueried;
    for (const SimFound &f : r.found)
        if (f.resident == resident && f.time <= m_time)
            return Status::Found;
    for (const SimDetection &d : r.detections)
        if (d.resident == resident && !d.available && d.first <= m_time)
            return Status::MetUnavailable;
    return Status::Wanted;
}

QColor SimulationOverlayItem::statusColour(Status status)
{
    switch (status) {
    case Status::Wanted:
        return {0xd6, 0x27, 0x28};
    case Status::MetUnavailable:
        return {0xf0, 0x8c, 0x00};
    case Status::Found:
        return {0x2c, 0xa0, 0x2c};
    case Status::NotQueried:
        break;
    }
    return {0x9a, 0x9a, 0x9a};
}

QRectF SimulationOverlayItem::boundingRect() const
{
    return m_bounds;
}

void SimulationOverlayItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    const TraceFrame *f = frame();
    if (!f)
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    // The trail so far: the frames up to the one shown.
    const qsizetype shown = qsizetype(f - m_run->result.trace.data()) + 1;
    QPen trail(QColor(0x1f, 0x4f, 0xd0, 150), 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    trail.setCosmetic(true);
    painter->setPen(trail);
    painter->setBrush(Qt::NoBrush);
    // On a building, each level draws the trail's pieces on it (a ride breaks it).
    const qsizetype count = std::min(shown, m_trail.size());
    for (qsizetype from = 0; from < count;) {
        qsizetype to = from;
        while (to + 1 < count && m_trailLevel[size_t(to + 1)] == m_trailLevel[size_t(from)])
            ++to;
        if (m_trailLevel[size_t(from)] == m_level || m_run->floor().levelCount() == 1)
            painter->drawPolyline(m_trail.constData() + from, int(to - from + 1));
        from = to + 1;
    }
    paintEvents(painter);
    paintResidents(painter, *f);
    paintRobot(painter, *f);
    paintLabels(painter, *f);
}

void SimulationOverlayItem::paintEvents(QPainter *p) const
{
    // Where the robot met a queried resident who was unavailable (orange) or found one (green).
    QPen ring(Qt::black, 3);
    ring.setCosmetic(true);
    p->setBrush(Qt::NoBrush);
    for (const SimDetection &d : m_run->result.detections) {
        if (!d.queried || d.available || d.first > m_time)
            continue;
        const TraceFrame *at = m_run->frameAt(d.first);
        if (!onLevel(at->residentRegions[size_t(d.resident)]))
            continue;
        ring.setColor(statusColour(Status::MetUnavailable));
        p->setPen(ring);
        p->drawEllipse(doc::qtPoint(at->residents[size_t(d.resident)]), 0.7, 0.7);
    }
    for (const SimFound &found : m_run->result.found) {
        if (found.time > m_time)
            continue;
        if (const TraceFrame *at = m_run->frameAt(found.time); at && !onLevel(at->robotRegion))
            continue;
        ring.setColor(statusColour(Status::Found));
        p->setPen(ring);
        p->drawEllipse(doc::qtPoint(found.position), 0.7, 0.7);
    }
}

void SimulationOverlayItem::paintResidents(QPainter *p, const TraceFrame &f) const
{
    QPen outline(Qt::white, 1.5);
    outline.setCosmetic(true);
    p->setPen(outline);
    for (size_t i = 0; i < f.residents.size(); ++i) {
        if (f.residentRegions[i] < 0 || !onLevel(f.residentRegions[i]))
            continue; // absent that day, or on another level
        const Status s = status(int(i));
        p->setBrush(statusColour(s));
        const qreal radius = s == Status::NotQueried ? kResidentRadius * 0.75 : kResidentRadius;
        p->drawEllipse(doc::qtPoint(f.residents[i]), radius, radius);
    }
}

void SimulationOverlayItem::paintRobot(QPainter *p, const TraceFrame &f) const
{
    if (!onLevel(f.robotRegion))
        return;
    const qreal range = m_run->home().params.sensingRange;
    QPen dashed(QColor(0x1f, 0x4f, 0xd0, 160), 1.5, Qt::DashLine);
    dashed.setCosmetic(true);
    p->setPen(dashed);
    p->setBrush(QColor(0x1f, 0x4f, 0xd0, 28));
    p->drawEllipse(doc::qtPoint(f.robot), range, range);
    QPen outline(Qt::white, 2);
    outline.setCosmetic(true);
    p->setPen(outline);
    p->setBrush(kRobot);
    p->drawEllipse(doc::qtPoint(f.robot), kRobotRadius, kRobotRadius);
}

void SimulationOverlayItem::paintLabels(QPainter *p, const TraceFrame &f) const
{
    const QTransform toDevice = p->worldTransform();
    p->save();
    p->resetTransform();
    QFont wanted = p->font();
    wanted.setBold(true);
    QFont other = p->font();
    other.setPointSizeF(other.pointSizeF() * 0.85);
    const QFontMetricsF fm(wanted);
    const QPen halo(QColor(255, 255, 255, 230), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    const qreal offset = std::max(6.0, toDevice.m11() * kResidentRadius + 3);
    const Home &home = m_run->home();
    for (size_t i = 0; i < f.residents.size(); ++i) {
        if (f.residentRegions[i] < 0 || !onLevel(f.residentRegions[i]))
            continue;
        const Status s = status(int(i));
        const Resident &r = home.residents[i];
        QString label = QString::fromStdString(r.name.empty() ? r.id : r.name);
        if (s == Status::NotQueried)
            label = label.section(QLatin1Char(' '), 0, 0); // first names keep the crowd readable
        else if (s == Status::Found)
            label += tr(" ✓");
        const QPointF at = toDevice.map(doc::qtPoint(f.residents[i])) + QPointF(offset, fm.ascent() / 2 - 1);
        doc::haloText(*p, at, label, s == Status::NotQueried ? other : wanted,
                      s == Status::NotQueried ? QColor(0x55, 0x55, 0x55) : statusColour(s).darker(130), halo);
    }
    if (onLevel(f.robotRegion)) {
        const QPointF robot = toDevice.map(doc::qtPoint(f.robot));
        doc::haloText(*p, robot + QPointF(-fm.horizontalAdvance(tr("Robot")) / 2, -toDevice.m11() * kRobotRadius - 5),
                      tr("Robot"), wanted, kRobot, halo);
    }
    p->restore();
}

} // namespace musb::ui
