#include "trajectoryitem.h"

#include "assignchanged.h"

#include "canvas/floorscene.h"
#include "canvas/regionitem.h"
#include "rendering/painting.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace musb::ui {

namespace {

const QColor kPassed(0x6f, 0x7f, 0x99, 150);
constexpr qreal kArrowSpacing = 70; // device pixels

void arrowHead(QPainter *p, const QPointF &at, const QPointF &direction, qreal size)
{
    const qreal len = std::hypot(direction.x(), direction.y());
    if (len <= 0)
        return;
    const QPointF d = direction / len;
    const QPointF n(-d.y(), d.x());
    p->drawPolygon(QPolygonF{at + d * size * 0.6, at - d * size * 0.6 + n * size * 0.55,
                             at - d * size * 0.6 - n * size * 0.55});
}

/// Arrows every kArrowSpacing pixels along a device-space polyline.
void arrows(QPainter *p, const QPolygonF &line, qreal size)
{
    qreal next = kArrowSpacing / 2, walked = 0;
    for (qsizetype i = 1; i < line.size(); ++i) {
        const QLineF seg(line[i - 1], line[i]);
        for (; next <= walked + seg.length(); next += kArrowSpacing)
            arrowHead(p, seg.pointAt((next - walked) / seg.length()), seg.p2() - seg.p1(), size);
        walked += seg.length();
    }
}

} // namespace

TrajectoryItem::TrajectoryItem()
{
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(20); // above regions (0–1) and doorways (10), below the tools' overlay
}

void TrajectoryItem::setSnapshot(const SnapshotPtr &snapshot)
{
    prepareGeometryChange();
    m_snapshot = snapshot;
    m_track.clear();
    m_badges.clear();
    m_content = m_bounds = QRectF();
    if (!hasPlan())
        return;
    const Plan &plan = *snapshot->plan;
    const Floor &floor = snapshot->pre->floor();
    m_track = plan.track.empty() ? plan.waypoints : plan.track;
    m_start = plan.from >= 0 ? doc::qtPoint(floor.rep(plan.from)) : QPointF();
    m_startLevel = plan.from >= 0 ? floor.level(plan.from) : 0;
    std::vector<int> badgeOf(size_t(floor.regionCount()), -1);
    int number = 0;
    for (const doc::PlanSequence &s : doc::planSequences(plan)) {
        if (s.kind != ActionKind::Search)
            continue;
        int &b = badgeOf[size_t(s.region)];
        if (b < 0) {
            b = int(m_badges.size());
            const Region &region = snapshot->pre->home().regions[size_t(s.region)]; // the floor's order
            Badge badge;
            badge.at = doc::qtPoint(floor.rep(s.region));
            badge.room = RegionItem::outline(region).boundingRect();
            badge.label = RegionItem::labelOf(region);
            badge.subtitle = FloorScene::roomSubtitle(snapshot->pre->home(), region.id);
            badge.firstStart = s.start;
            badge.level = floor.level(s.region);
            m_badges.push_back(badge);
        }
        Badge &badge = m_badges[size_t(b)];
        badge.numbers << QString::number(++number);
        badge.lastEnd = s.end;
        badge.cut = badge.cut || s.isCut();
    }
    for (Badge &b : m_badges) { // "1,4,7", or "1,4,7,…" after three
        const QStringList shown = b.numbers.size() > 4 ? b.numbers.mid(0, 3) << QStringLiteral("…") : b.numbers;
        b.text = shown.join(QLatin1Char(','));
    }
    const auto include = [this](const QPointF &p) { m_content = m_content.united(QRectF(p, QSizeF(1e-3, 1e-3))); };
    for (const Waypoint &w : m_track)
        include(doc::qtPoint(w.position));
    if (plan.from >= 0)
        include(m_start);
    for (const Badge &b : m_badges)
        m_content = m_content.united(b.room); // a badge sits in its room (badgeRects)
    updateBounds();
    update();
}

void TrajectoryItem::setPixelsPerMetre(qreal pixelsPerMetre)
{
    if (pixelsPerMetre > 0 && assignChanged(m_pixelsPerMetre, pixelsPerMetre)) {
        prepareGeometryChange();
        updateBounds();
    }
}

QSizeF TrajectoryItem::badgeSize(const QFontMetricsF &fm, const QString &text)
{
    return {std::max<qreal>(24, fm.horizontalAdvance(text) + 12), std::max<qreal>(22, fm.height() + 6)};
}

void TrajectoryItem::updateBounds()
{
    // The farthest any pixel-sized mark reaches from its point: a badge half its width to the
    // side, and every badge stacked above the robot's ring (badgeRects); the path's arrows, pens
    // and the start's ring stay within kRobotRing.
    QFont bold;
    bold.setBold(true);
    const QFontMetricsF fm(bold);
    qreal widest = 0, stacked = kRobotRing;
    for (const Badge &b : m_badges) {
        const QSizeF size = badgeSize(fm, b.text);
        widest = std::max(widest, size.width());
        stacked += size.height() + kBadgeGap;
    }
    const qreal pixels = std::max(stacked, widest / 2 + kRobotRing) + 8; // and the pens, the font's spread
    const qreal margin = m_pixelsPerMetre > 0 ? std::max<qreal>(1, pixels / m_pixelsPerMetre) : 5;
    m_bounds = m_content.isNull() ? QRectF() : m_content.adjusted(-margin, -margin, margin, margin);
}

void TrajectoryItem::setTime(Seconds t)
{
    if (assignChanged(m_time, t))
        update();
}

void TrajectoryItem::setLevel(int level)
{
    if (assignChanged(m_level, level))
        update();
}

bool TrajectoryItem::robotShown() const
{
    return hasPlan() && m_snapshot->plan->levelAt(m_time) == m_level;
}

std::pair<std::vector<QPolygonF>, std::vector<QPolygonF>> TrajectoryItem::pathPieces() const
{
    struct Point { Seconds t; QPointF at; int level; };
    std::vector<Point> points;
    points.reserve(m_track.size() + 1);
    const Point now{m_time, robotPosition(), hasPlan() ? m_snapshot->plan->levelAt(m_time) : 0};
    bool nowAdded = false;
    for (const Waypoint &w : m_track) {
        if (!nowAdded && w.time > m_time) {
            points.push_back(now);
            nowAdded = true;
        }
        points.push_back({w.time, doc::qtPoint(w.position), w.level});
    }
    if (!nowAdded)
        points.push_back(now);
    // A ride (its ends on two levels) breaks the path: each level draws its own pieces.
    std::vector<QPolygonF> passed, ahead;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        const Point &a = points[i], &b = points[i + 1];
        if (a.level != m_level || b.level != m_level)
            continue;
        std::vector<QPolygonF> &pieces = b.t <= m_time ? passed : ahead;
        if (pieces.empty() || pieces.back().isEmpty() || pieces.back().back() != a.at)
            pieces.push_back(QPolygonF{a.at});
        pieces.back() << b.at;
    }
    if (passed.empty() && now.level == m_level)
        passed.push_back(QPolygonF{now.at}); // the path's first mark before the robot moves
    if (ahead.empty() && now.level == m_level)
        ahead.push_back(QPolygonF{now.at});
    return {passed, ahead};
}

QPointF TrajectoryItem::robotPosition() const
{
    return hasPlan() ? doc::qtPoint(m_snapshot->plan->positionAt(m_time)) : QPointF();
}

QRectF TrajectoryItem::boundingRect() const { return m_bounds; }

void TrajectoryItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (!hasPlan() || m_track.empty())
        return;
    // Everything in device pixels so that widths, arrows and text stay the same at any zoom.
    const QTransform toDevice = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    paintPath(painter, toDevice);
    paintBadges(painter, toDevice);
    paintRobot(painter, toDevice);
    painter->restore();
}

void TrajectoryItem::paintPath(QPainter *p, const QTransform &toDevice) const
{
    auto [passedWorld, aheadWorld] = pathPieces();
    std::vector<QPolygonF> passed, ahead;
    for (const QPolygonF &piece : passedWorld)
        passed.push_back(toDevice.map(piece));
    for (const QPolygonF &piece : aheadWorld)
        ahead.push_back(toDevice.map(piece));

    p->setBrush(Qt::NoBrush);
    p->setPen(QPen(kPassed, 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (const QPolygonF &piece : passed)
        p->drawPolyline(piece);
    p->setPen(QPen(QColor(255, 255, 255, 210), 7.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (const QPolygonF &piece : ahead)
        p->drawPolyline(piece);
    p->setPen(QPen(doc::palette::path, 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (const QPolygonF &piece : ahead)
        p->drawPolyline(piece);

    p->setPen(QPen(Qt::white, 1));
    p->setBrush(kPassed);
    for (const QPolygonF &piece : passed)
        arrows(p, piece, 11);
    p->setBrush(doc::palette::path);
    for (const QPolygonF &piece : ahead)
        arrows(p, piece, 14);

    if (m_startLevel == m_level) {
        p->setPen(QPen(doc::palette::start, 3.5));
        p->setBrush(Qt::NoBrush);
        p->drawEllipse(toDevice.map(m_start), 13, 13);
    }
}

std::vector<QRectF> TrajectoryItem::badgeRects(const QTransform &toDevice, const QFont &font) const
{
    const QFontMetricsF fm(font);
    QFont plain = font;
    plain.setBold(false);
    const QFontMetricsF nameMetrics(plain);
    // A badge under the robot would be hidden by it (the robot rests in the room it searched
    // last, or in a corridor between small rooms): such badges move up to sit just above the
    // robot's ring, stacked one above the other so that none hides another.
    const QPointF robot = toDevice.map(robotPosition());
    std::vector<QRectF> rects;
    qreal stack = robot.y() - kRobotRing; // the next moved badge's bottom
    for (const Badge &b : m_badges) {
        const QSizeF size = badgeSize(fm, b.text);
        QRectF r(toDevice.map(b.at) - QPointF(size.width() / 2, size.height() / 2), size);
        // The room's name (RegionItem: centred, one or two lines, where it fits): not hidden.
        const QRectF room = toDevice.mapRect(b.room);
        if (const QRectF name = RegionItem::labelRect(room, nameMetrics, b.label, b.subtitle);
            !name.isNull() && r.intersects(name)) {
            if (name.bottom() + 1 + r.height() <= room.bottom() - 1)
                r.moveTop(name.bottom() + 1);
            else if (name.top() - 1 - r.height() >= room.top() + 1)
                r.moveBottom(name.top() - 1);
        }
        if (r.adjusted(-kRobotRing, -kRobotRing, kRobotRing, kRobotRing).contains(robot)) {
            r.moveCenter(QPointF(robot.x(), r.center().y()));
            r.moveBottom(stack);
            stack = r.top() - kBadgeGap;
        }
        rects.push_back(r);
    }
    return rects;
}

void TrajectoryItem::paintBadges(QPainter *p, const QTransform &toDevice) const
{
    QFont f = p->font();
    f.setBold(true);
    p->setFont(f);
    const std::vector<QRectF> rects = badgeRects(toDevice, f);
    for (size_t i = 0; i < m_badges.size(); ++i) {
        const Badge &b = m_badges[i];
        if (b.level != m_level)
            continue;
        const QRectF &r = rects[i];
        const bool done = b.lastEnd <= m_time;
        const bool active = b.firstStart <= m_time && m_time < b.lastEnd;
        const QColor ink = done ? kPassed : doc::palette::path;
        p->setPen(QPen(ink, active ? 4 : 2.5, b.cut ? Qt::DotLine : Qt::SolidLine));
        p->setBrush(active ? QColor(0xff, 0xf0, 0xc0) : QColor(Qt::white));
        p->drawRoundedRect(r, r.height() / 2, r.height() / 2);
        p->setPen(ink);
        p->drawText(r, Qt::AlignCenter, b.text);
    }
}

void TrajectoryItem::paintRobot(QPainter *p, const QTransform &toDevice) const
{
    if (!robotShown())
        return;
    const QPointF at = toDevice.map(robotPosition());
    p->setPen(QPen(QColor(255, 255, 255, 230), 3));
    p->setBrush(doc::palette::robot);
    p->drawEllipse(at, 9, 9);
    p->setPen(QPen(doc::palette::robot, 2));
    p->setBrush(Qt::NoBrush);
    p->drawEllipse(at, kRobotRing - 2, kRobotRing - 2);
}

} // namespace musb::ui
