#include "rendering/planrenderer.h"

#include <QCoreApplication>
#include <QLocale>

#include "rendering/painting.h"
#include "rendering/pngimage.h"
#include "document/plansequence.h"
#include "document/qtstring.h"

#include "planning/planstep.h"

#include <QFile>
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QLinearGradient>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QPolygonF>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace musb::doc {

namespace {

// Scene units: the scene is kSceneWidth wide; text sizes are pixels of that scene.
constexpr qreal kMargin = 24;
constexpr qreal kTitleHeight = 46;
constexpr qreal kLegendWidth = 190;
constexpr qreal kTimelineGap = 28;
constexpr qreal kTimelineHeight = 118;
constexpr qreal kMaxFloorHeight = 1500;
constexpr qreal kLevelLabelHeight = 28; ///< a building's level names over their drawings
constexpr qreal kLevelGap = 48;         ///< between two levels drawn side by side
constexpr qreal kArrowSpacing = 80;

const QColor kOutline(0x33, 0x33, 0x33);
const QColor kDoorway(0xff, 0xff, 0xff);
const QColor kClosedDoor(0xb0, 0x1c, 0x1c);
const QColor kText(0x20, 0x20, 0x20);

QString hhmm(Seconds t) { return qs(formatTimeOfDay(t)).left(5); }

void arrowHead(QPainter &p, const QPointF &tip, const QPointF &direction, qreal size)
{
    const qreal len = std::hypot(direction.x(), direction.y());
    if (len <= 0)
        return;
    const QPointF d = direction / len;
    const QPointF n(-d.y(), d.x());
    const QPolygonF head{tip + d * size * 0.6, tip - d * size * 0.6 + n * size * 0.55,
                         tip - d * size * 0.6 - n * size * 0.55};
    p.drawPolygon(head);
}

/// A tick step in minutes giving at most about ten ticks over span seconds.
int tickMinutes(Seconds span)
{
    for (int m : {1, 2, 5, 10, 15, 20, 30, 60, 120})
        if (span / (m * 60.0) <= 10)
            return m;
    return 240;
}

} // namespace

/// Where everything goes in scene units, and the world → scene mapping of the floor.
struct PlanRenderer::Layout final
{
    QSizeF scene;
    QRectF title;
    QRectF floor;    ///< the box the floor is fitted into
    QRectF legend;
    QRectF timeline;
    QTransform world; ///< world (y up) → scene (y down); of the first level drawn
    std::vector<QTransform> levelWorld; ///< the same per level (a building's levels side by side)
    std::vector<QRectF> levelBox;       ///< where each level drawn lies (empty if not drawn)
    std::vector<QPolygonF> regions;     ///< empty for a region not drawn

    QPointF map(const Point &p, int level) const
    {
        return levelWorld[static_cast<size_t>(level)].map(QPointF(p.x(), p.y()));
    }
    std::vector<Real> heat;
    Real heatMax = 0;
};

void PlanRenderer::setHome(const Home &home, const Floor &floor)
{
    m_home = &home;
    m_floor = &floor;
}

void PlanRenderer::setPlan(const Plan *plan) { m_plan = plan; }
void PlanRenderer::setTime(Seconds t) { m_time = t; }
void PlanRenderer::setTitle(const QString &title) { m_title = title; }
void PlanRenderer::setHeatLayer(HeatLayer layer) { m_layer = std::move(layer); }
void PlanRenderer::setLevel(int level) { m_level = level; }

QRectF PlanRenderer::floorArea() const
{
    const Layout l = layout();
    QRectF area;
    for (const QRectF &box : l.levelBox)
        if (!box.isNull())
            area |= box.adjusted(0, -kLevelLabelHeight, 0, 0);
    return area.isNull() ? l.floor : area.adjusted(-8, -4, 8, 8);
}

bool PlanRenderer::shows(RegionIndex r) const
{
    return m_level < 0 || m_floor->level(r) == m_level;
}

Seconds PlanRenderer::shownTime() const
{
    if (!m_plan)
        return 0;
    const Seconds start = m_plan->query.start;
    return std::clamp(m_time.value_or(start), start, std::max(start, m_plan->query.start + m_plan->steps * m_plan->dt));
}

int PlanRenderer::step() const
{
    return m_plan ? planStep(*m_plan, m_time.value_or(m_plan->query.start)) : -1;
}

std::vector<Real> PlanRenderer::heat() const
{
    return m_plan && m_floor ? rewardPerSquareMetre(*m_plan, step(), *m_floor) : std::vector<Real>();
}

QColor PlanRenderer::heatColour(Real v, Real max)
{
    // White → light red → red, as Fig. 1 (red: high, white: low).
    static const QColor stops[] = {QColor(0xff, 0xff, 0xff), QColor(0xfc, 0xbb, 0xa1),
                                   QColor(0xfb, 0x6a, 0x4a), QColor(0xcb, 0x18, 0x1d)};
    const qreal x = max > 0 ? std::clamp(qreal(v / max), qreal(0), qreal(1)) * 3 : 0;
    const int i = std::min(2, int(x));
    const qreal f = x - i;
    const QColor &a = stops[i];
    const QColor &b = stops[i + 1];
    return QColor::fromRgbF(float(a.redF() + (b.redF() - a.redF()) * f),
                            float(a.greenF() + (b.greenF() - a.greenF()) * f),
                            float(a.blueF() + (b.blueF() - a.blueF()) * f));
}

PlanRenderer::Layout PlanRenderer::layout() const
{
    Layout l;
    const qreal w = kSceneWidth;
    l.title = QRectF(kMargin, kMargin, w - 2 * kMargin, kTitleHeight);
    // Several levels drawn: each in a panel of its own, side by side, its name above it.
    const int levels = m_floor ? m_floor->levelCount() : 1;
    const bool panels = levels > 1 && m_level < 0;
    const qreal labelHeight = levels > 1 ? kLevelLabelHeight : 0;
    QRectF box(kMargin, l.title.bottom() + labelHeight, w - 2 * kMargin - kLegendWidth, 0);
    const qreal inf = std::numeric_limits<qreal>::infinity();
    std::vector<QRectF> bounds(static_cast<size_t>(levels));
    std::vector<qreal> minX(static_cast<size_t>(levels), inf), maxX(static_cast<size_t>(levels), -inf);
    std::vector<qreal> minY(static_cast<size_t>(levels), inf), maxY(static_cast<size_t>(levels), -inf);
    if (m_floor)
        for (RegionIndex r = 0; r < m_floor->regionCount(); ++r) {
            if (!shows(r))
                continue;
            const auto i = static_cast<size_t>(panels ? m_floor->level(r) : 0);
            for (const Point &pt : m_floor->polygon(r).outer()) {
                minX[i] = std::min(minX[i], pt.x());
                maxX[i] = std::max(maxX[i], pt.x());
                minY[i] = std::min(minY[i], pt.y());
                maxY[i] = std::max(maxY[i], pt.y());
            }
        }
    const int columns = panels ? levels : 1;
    qreal totalWidth = 0, tallest = 0;
    for (size_t i = 0; i < static_cast<size_t>(columns); ++i) {
        if (!std::isfinite(minX[i]))
            minX[i] = minY[i] = 0, maxX[i] = maxY[i] = 1;
        totalWidth += std::max(1e-6, maxX[i] - minX[i]);
        tallest = std::max(tallest, std::max(1e-6, maxY[i] - minY[i]));
    }
    const qreal gaps = kLevelGap * (columns - 1);
    qreal scale = (box.width() - gaps) / totalWidth;
    if (tallest * scale > kMaxFloorHeight)
        scale = kMaxFloorHeight / tallest;
    box.setHeight(tallest * scale);
    l.floor = box;
    qreal left = box.left() + (box.width() - totalWidth * scale - gaps) / 2;
    l.levelWorld.resize(static_cast<size_t>(levels));
    l.levelBox.resize(static_cast<size_t>(levels));
    for (int level = 0; level < levels; ++level) {
        const auto i = static_cast<size_t>(panels ? level : 0);
        const QTransform world(scale, 0, 0, -scale, left - minX[i] * scale, box.top() + maxY[i] * scale);
        l.levelWorld[static_cast<size_t>(level)] = world;
        if (panels || m_level < 0 || level == m_level)
            l.levelBox[static_cast<size_t>(level)] =
                QRectF(left, box.top(), (maxX[i] - minX[i]) * scale, (maxY[i] - minY[i]) * scale);
        if (panels)
            left += (maxX[i] - minX[i]) * scale + kLevelGap;
    }
    l.world = l.levelWorld[static_cast<size_t>(std::max(0, m_level))];
    l.legend = QRectF(box.right() + 16, box.top(), kLegendWidth - 16, std::max(box.height(), 420.0));
    const qreal timelineTop = std::max(box.bottom(), l.legend.bottom()) + kTimelineGap;
    l.timeline = QRectF(kMargin, timelineTop, w - 2 * kMargin, m_plan ? kTimelineHeight : 0);
    l.scene = QSizeF(w, l.timeline.bottom() + kMargin);
    if (m_floor)
        for (RegionIndex r = 0; r < m_floor->regionCount(); ++r) {
            QPolygonF polygon;
            if (shows(r))
                for (const Point &pt : m_floor->polygon(r).outer())
                    polygon << l.map(pt, m_floor->level(r));
            l.regions.push_back(polygon);
        }
    l.heat = m_layer.values.empty() ? heat() : m_layer.values;
    for (Real v : l.heat)
        l.heatMax = std::max(l.heatMax, v);
    return l;
}

QSizeF PlanRenderer::sceneSize() const { return layout().scene; }

QTransform PlanRenderer::worldTransform(const QRectF &target) const
{
    const QSizeF scene = sceneSize();
    const qreal s = std::min(target.width() / scene.width(), target.height() / scene.height());
    const QTransform toTarget = QTransform::fromTranslate(target.left() + (target.width() - scene.width() * s) / 2,
                                                          target.top() + (target.height() - scene.height() * s) / 2)
                                    .scale(s, s);
    return layout().world * toTarget;
}

QString PlanRenderer::title(bool idsOnly) const
{
    if (!m_title.isEmpty())
        return m_title;
    if (!m_plan)
        return m_home ? qs(m_home->name) : QString();
    QStringList names;
    for (const std::string &id : m_plan->query.find) {
        const Resident *r = m_home ? m_home->findResident(id) : nullptr;
        names << (r && !r->name.empty() && !idsOnly ? qs(r->name) + QStringLiteral(" (") + qs(id) + u')' : qs(id));
    }
    const Seconds t = shownTime(); // the time the studio shows, not its step's start
    const QString shown = m_layer.values.empty() ? QCoreApplication::translate("musb::doc", "reward") : m_layer.title;
    return QCoreApplication::translate("musb::doc", "Find %1 · %2 %3–%4 from %5 · %6 at %7")
        .arg(names.join(QStringLiteral(", ")), qs(m_plan->query.date.toString()), hhmm(m_plan->query.start),
             hhmm(m_plan->query.deadline), m_floor && m_plan->from >= 0 ? qs(m_floor->regionId(m_plan->from)) : QString(),
             shown, qs(formatTimeOfDay(t)));
}

void PlanRenderer::paint(QPainter &p, const QRectF &target) const
{
    const Layout l = layout();
    const qreal s = std::min(target.width() / l.scene.width(), target.height() / l.scene.height());
    p.save();
    p.translate(target.left() + (target.width() - l.scene.width() * s) / 2,
                target.top() + (target.height() - l.scene.height() * s) / 2);
    p.scale(s, s);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    p.fillRect(QRectF(QPointF(0, 0), l.scene), Qt::white);

    const QFont titleFont = pixelFont(22, true);
    p.setFont(titleFont);
    p.setPen(kText);
    QString text = title();
    if (QFontMetricsF(titleFont).horizontalAdvance(text) > l.title.width())
        text = title(true);
    p.drawText(l.title, Qt::AlignLeft | Qt::AlignVCenter,
               QFontMetricsF(titleFont).elidedText(text, Qt::ElideMiddle, l.title.width()));
    if (m_floor && m_home) {
        paintFloor(p, l);
        paintTrajectory(p, l);
        paintLabels(p, l);
        paintMarkers(p, l); // over the labels, which avoid them where they can
        paintLegend(p, l);
    }
    if (m_plan && m_floor)
        paintTimeline(p, l);
    p.restore();
}

void PlanRenderer::paintFloor(QPainter &p, const Layout &l) const
{
    const Seconds t = m_plan ? m_plan->query.start + std::max(0, step()) * m_plan->dt : 0;
    for (RegionIndex r = 0; r < m_floor->regionCount(); ++r) {
        if (!shows(r))
            continue;
        const QColor fill = l.heat.empty() ? QColor(0xf2, 0xf2, 0xf2) : heatColour(l.heat[size_t(r)], l.heatMax);
        p.setPen(QPen(kOutline, 1.6, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
        p.setBrush(fill);
        p.drawPolygon(l.regions[size_t(r)]);
        if (!m_floor->robotAllowedAt(r, t)) { // barred for the robot now: hatched
            p.setPen(Qt::NoPen);
            p.setBrush(QBrush(QColor(0x55, 0x55, 0x55, 120), Qt::BDiagPattern));
            p.drawPolygon(l.regions[size_t(r)]);
        }
    }
    for (const Doorway &d : m_home->doorways) {
        const int level = std::max(0, m_home->levelIndex(d.level));
        if (m_level >= 0 && level != m_level)
            continue;
        const QPointF a = l.map(d.a, level);
        const QPointF b = l.map(d.b, level);
        p.setPen(QPen(kDoorway, 4.5, Qt::SolidLine, Qt::FlatCap));
        p.drawLine(a, b);
        if (d.closed) {
            p.setPen(QPen(kClosedDoor, 3, Qt::DashLine, Qt::FlatCap));
            p.drawLine(a, b);
        }
    }
    if (m_floor->levelCount() > 1) { // each level's name over its drawing
        const QFont f = pixelFont(16, true);
        p.setFont(f);
        p.setPen(kText);
        for (int level = 0; level < m_floor->levelCount(); ++level) {
            const QRectF box = l.levelBox[static_cast<size_t>(level)];
            if (box.isNull())
                continue;
            const QRectF label(box.left(), box.top() - kLevelLabelHeight, std::max(box.width(), 200.0), kLevelLabelHeight);
            QString text = qs(m_floor->levelName(level));
            if (size_t(level) < m_levelNotes.size() && !m_levelNotes[size_t(level)].isEmpty())
                text += QStringLiteral("  ·  ") + m_levelNotes[size_t(level)];
            p.drawText(label.adjusted(0, 0, std::max(0.0, box.width() * 0.6), 0), Qt::AlignLeft | Qt::AlignVCenter, text);
        }
    }
}

std::vector<std::vector<QPointF>> PlanRenderer::trajectory(const Layout &l) const
{
    std::vector<std::vector<QPointF>> pieces;
    if (!m_plan || m_plan->from < 0)
        return pieces;
    int pieceLevel = -2;
    auto add = [&](const Point &pt, int level) {
        if (m_level >= 0 && level != m_level) {
            pieceLevel = -2; // off the level drawn: the next point on it starts a new piece
            return;
        }
        if (level != pieceLevel || pieces.empty())
            pieces.emplace_back();
        pieceLevel = level;
        std::vector<QPointF> &points = pieces.back();
        const QPointF q = l.map(pt, level);
        if (points.empty() || QLineF(points.back(), q).length() > 1e-6)
            points.push_back(q);
    };
    add(m_floor->rep(m_plan->from), m_floor->level(m_plan->from));
    for (const PlanSequence &s : planSequences(*m_plan)) {
        const DrivePath *drive = s.kind == ActionKind::Drive
                                     ? m_floor->drive(s.region, s.to, s.connector >= 0 ? s.connector : -2)
                                     : nullptr;
        if (!drive)
            continue;
        // A drive cut at the horizon ends where the robot is then, along the in-region path.
        Real left = s.isCut() ? s.steps * m_plan->dt * m_home->params.robotSpeed
                              : std::numeric_limits<Real>::infinity();
        for (size_t i = 1; i < drive->path.size() && left > 0; ++i) {
            const Point &a = drive->path[i - 1];
            const Point &b = drive->path[i];
            if (drive->isRide() && i == drive->doorVertex) { // the ride: on to the other level
                left -= drive->rideLength;
                if (left > 0)
                    add(b, m_floor->level(drive->to));
                continue;
            }
            const int level = drive->isRide() && i > drive->doorVertex ? m_floor->level(drive->to)
                                                                       : m_floor->level(drive->from);
            const Real len = std::hypot(b.x() - a.x(), b.y() - a.y());
            const Real f = len > left ? left / len : 1;
            add(Point(a.x() + (b.x() - a.x()) * f, a.y() + (b.y() - a.y()) * f), level);
            left -= len;
        }
    }
    std::erase_if(pieces, [](const std::vector<QPointF> &piece) { return piece.empty(); });
    return pieces;
}

void PlanRenderer::paintTrajectory(QPainter &p, const Layout &l) const
{
    for (const std::vector<QPointF> &piece : trajectory(l))
        paintPath(p, piece);
}

void PlanRenderer::paintPath(QPainter &p, const std::vector<QPointF> &points)
{
    if (points.empty())
        return;
    const QPolygonF line(QList<QPointF>(points.begin(), points.end()));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(255, 255, 255, 200), 7.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(palette::path, 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);

    // Direction arrows every kArrowSpacing along the path.
    p.setPen(QPen(Qt::white, 1.2));
    p.setBrush(palette::path);
    qreal next = kArrowSpacing / 2;
    qreal walked = 0;
    for (size_t i = 1; i < points.size(); ++i) {
        const QLineF seg(points[i - 1], points[i]);
        while (next <= walked + seg.length()) {
            arrowHead(p, seg.pointAt((next - walked) / seg.length()), points[i] - points[i - 1], 15);
            next += kArrowSpacing;
        }
        walked += seg.length();
    }

}

void PlanRenderer::paintMarkers(QPainter &p, const Layout &l) const
{
    const std::vector<std::vector<QPointF>> pieces = trajectory(l);
    if (pieces.empty())
        return;
    const bool startShown = shows(m_plan->from);
    const QPointF start = pieces.front().front();
    // Search sequences: one badge per searched room with the searches' order numbers.
    std::vector<QStringList> numbers(size_t(m_floor->regionCount()));
    std::vector<bool> cut(size_t(m_floor->regionCount()), false);
    int number = 0;
    for (const PlanSequence &s : planSequences(*m_plan))
        if (s.kind == ActionKind::Search) {
            numbers[size_t(s.region)] << QString::number(++number);
            cut[size_t(s.region)] = cut[size_t(s.region)] || s.isCut();
        }
    const QFont numberFont = pixelFont(14, true);
    const QFontMetricsF fm(numberFont);
    p.setFont(numberFont);
    for (RegionIndex r = 0; r < m_floor->regionCount(); ++r) {
        if (numbers[size_t(r)].isEmpty() || !shows(r))
            continue;
        QStringList shown = numbers[size_t(r)];
        if (shown.size() > 4)
            shown = shown.mid(0, 3) << QStringLiteral("…");
        const QString text = shown.join(QStringLiteral(","));
        const QPointF c = l.map(m_floor->rep(r), m_floor->level(r));
        const qreal w = std::max<qreal>(26, fm.horizontalAdvance(text) + 14);
        const QRectF badge(c - QPointF(w / 2, 13), QSizeF(w, 26));
        p.setPen(QPen(palette::path, 3, cut[size_t(r)] ? Qt::DotLine : Qt::SolidLine));
        p.setBrush(Qt::white);
        p.drawRoundedRect(badge, 13, 13);
        p.setPen(palette::path);
        p.drawText(badge, Qt::AlignCenter, text);
    }
    // The start: a green ring around rep(from), on top of everything at that point.
    if (startShown) {
        p.setPen(QPen(palette::start, 4.5));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(start, 21, 21);
    }
    // The end, where the plan ends: on the level drawn, or off it (no marker).
    if (m_level >= 0 && m_plan->levelAt(m_plan->query.start + m_plan->steps * m_plan->dt) != m_level)
        return;
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(palette::robot);
    p.drawRect(QRectF(pieces.back().back() - QPointF(7, 7), QSizeF(14, 14)));
}

void PlanRenderer::paintLabels(QPainter &p, const Layout &l) const
{
    // Obstacles to keep labels off: the path's points (densified) and the markers.
    std::vector<QPointF> obstacles;
    for (const std::vector<QPointF> &path : trajectory(l))
        for (size_t i = 1; i < path.size(); ++i) {
            const QLineF seg(path[i - 1], path[i]);
            const int n = std::max(1, int(seg.length() / 6));
            for (int k = 0; k <= n; ++k)
                obstacles.push_back(seg.pointAt(qreal(k) / n));
        }
    if (m_plan)
        for (const PlanSequence &s : planSequences(*m_plan))
            if (s.kind == ActionKind::Search && shows(s.region)) {
                const QPointF c = l.map(m_floor->rep(s.region), m_floor->level(s.region));
                for (qreal dx = -24; dx <= 24; dx += 6)
                    for (qreal dy = -12; dy <= 12; dy += 6)
                        obstacles.push_back(c + QPointF(dx, dy));
            }
    for (RegionIndex r = 0; r < m_floor->regionCount(); ++r) {
        if (!shows(r))
            continue;
        const QPolygonF &polygon = l.regions[size_t(r)];
        const Region &region = m_home->regions[size_t(r)];
        const QPointF centre = l.map(m_floor->rep(r), m_floor->level(r));
        // The name where it fits and stays clear of the path, else the (short) id, else smaller.
        const QString name = region.name.empty() ? qs(region.id) : qs(region.name);
        qreal best = std::numeric_limits<qreal>::infinity();
        QRectF bestRect;
        QString bestText;
        QFont bestFont;
        for (const auto &[size, text, penalty] : {std::tuple{15.0, name, 0.0}, std::tuple{15.0, qs(region.id), 4.0},
                                                  std::tuple{12.0, name, 6.0}, std::tuple{12.0, qs(region.id), 8.0}}) {
            const QFont f = pixelFont(size);
            const QFontMetricsF fm(f);
            const QSizeF box(fm.horizontalAdvance(text) + 4, fm.height());
            for (const QPointF &offset : {QPointF(0, 0), QPointF(0, -24), QPointF(0, 24), QPointF(0, -40),
                                          QPointF(0, 40), QPointF(-30, -20), QPointF(30, 20), QPointF(30, -20),
                                          QPointF(-30, 20)}) {
                const QRectF rect(centre + offset - QPointF(box.width() / 2, box.height() / 2), box);
                if (!polygon.containsPoint(rect.topLeft(), Qt::OddEvenFill)
                    || !polygon.containsPoint(rect.topRight(), Qt::OddEvenFill)
                    || !polygon.containsPoint(rect.bottomLeft(), Qt::OddEvenFill)
                    || !polygon.containsPoint(rect.bottomRight(), Qt::OddEvenFill))
                    continue;
                const QRectF grown = rect.adjusted(-6, -6, 6, 6);
                const auto hits = std::count_if(obstacles.begin(), obstacles.end(),
                                                [&](const QPointF &q) { return grown.contains(q); });
                const qreal score = qreal(hits) * 10 + QLineF(centre, centre + offset).length() / 10 + penalty;
                if (score < best) {
                    best = score;
                    bestRect = rect;
                    bestText = text;
                    bestFont = f;
                }
            }
        }
        if (std::isfinite(best))
            haloText(p, QPointF(bestRect.left() + 2, bestRect.top() + QFontMetricsF(bestFont).ascent()), bestText, bestFont,
                     kText, QPen(QColor(255, 255, 255, 220), bestFont.pixelSize() * 0.28, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    }
}

namespace {

/// font, smaller until every word of text fits in width: a long word ("Aufenthaltswahrscheinlichkeit,")
/// cannot wrap, and would run past the image's edge.
QFont fittingWords(QFont font, const QString &text, qreal width)
{
    const QStringList words = text.split(u' ', Qt::SkipEmptyParts);
    const auto widest = [&] {
        qreal most = 0;
        for (const QString &word : words)
            most = std::max(most, QFontMetricsF(font).horizontalAdvance(word));
        return most;
    };
    while (font.pixelSize() > 9 && widest() > width)
        font.setPixelSize(font.pixelSize() - 1);
    return font;
}

} // namespace

void PlanRenderer::paintLegend(QPainter &p, const Layout &l) const
{
    const QFont f = pixelFont(14);
    const QFont bold = pixelFont(15, true);
    const QFontMetricsF fm(f);
    qreal y = l.legend.top();
    const qreal x = l.legend.left();
    if (!l.heat.empty()) {
        const bool reward = m_layer.values.empty();
        const QString heading = reward ? QCoreApplication::translate("musb::doc", "search reward") : m_layer.title;
        const QString unit = reward ? QCoreApplication::translate("musb::doc", "r(R,t) / A(R), per m²") : m_layer.unit;
        const qreal w = l.legend.width();
        p.setPen(kText);
        const auto wrapped = [&](const QString &text, const QFont &font) {
            const QFont fitted = fittingWords(font, text, w);
            p.setFont(fitted);
            const QRectF box = QFontMetricsF(fitted).boundingRect(QRectF(x, y, w, 200), Qt::TextWordWrap, text);
            p.drawText(QRectF(x, y, w, box.height()), Qt::TextWordWrap, text);
            y += box.height();
        };
        wrapped(heading, bold);
        y += 2;
        wrapped(unit, f);
        p.setFont(f);
        const auto [low, high] = std::minmax_element(l.heat.begin(), l.heat.end());
        if (*low == *high) {
            // One value everywhere: a scale of equal ticks ("0 0 0 0 0") would say nothing.
            const QRectF swatch(x, y + 10, 26, 26);
            p.setPen(QPen(kOutline, 1));
            p.setBrush(heatColour(*high, l.heatMax));
            p.drawRect(swatch);
            p.setPen(kText);
            const QString flat = QCoreApplication::translate("musb::doc", "%1 in every room: the map is flat")
                                     .arg(QLocale().toString(*high, 'g', 2));
            const QRectF flatBox(swatch.right() + 10, swatch.top(), w - swatch.width() - 10, 200);
            const QRectF used = fm.boundingRect(flatBox, Qt::TextWordWrap, flat);
            p.drawText(flatBox, Qt::TextWordWrap, flat);
            y = std::max(swatch.bottom(), used.bottom()) + 36;
            paintLegendEntries(p, l, y);
            return;
        }
        const QRectF bar(x, y + 10, 26, 240);
        QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
        for (int i = 0; i <= 12; ++i)
            gradient.setColorAt(i / 12.0, heatColour(i, 12));
        p.setPen(QPen(kOutline, 1));
        p.setBrush(gradient);
        p.drawRect(bar);
        for (int i = 0; i <= 4; ++i) {
            const qreal ty = bar.bottom() - bar.height() * i / 4;
            p.drawLine(QPointF(bar.right(), ty), QPointF(bar.right() + 6, ty));
            p.drawText(QPointF(bar.right() + 10, ty + fm.ascent() / 2 - 1),
                       QLocale().toString(l.heatMax * i / 4, 'g', 2));
        }
        y = bar.bottom() + 36;
    }
    paintLegendEntries(p, l, y);
}

void PlanRenderer::paintLegendEntries(QPainter &p, const Layout &l, qreal y) const
{
    const QFont f = pixelFont(14);
    const QFontMetricsF fm(f);
    const qreal x = l.legend.left();
    p.setFont(f);
    const qreal w = l.legend.width() - 34;
    auto entry = [&](const QString &text, auto &&symbol) {
        symbol(QPointF(x + 13, y));
        p.setPen(kText);
        // A line longer than the column ("Durchsuchungen, der Reihe nach") wraps under itself.
        const QRectF box = fm.boundingRect(QRectF(x + 34, 0, w, 200), Qt::TextWordWrap, text);
        if (box.height() < 1.5 * fm.height()) {
            p.drawText(QPointF(x + 34, y + fm.ascent() / 2 - 1), text);
            y += 30;
        } else {
            p.drawText(QRectF(x + 34, y - fm.height() / 2 - 1, w, box.height()), Qt::TextWordWrap, text);
            y += 30 + box.height() - fm.height();
        }
    };
    if (m_plan) {
        entry(QCoreApplication::translate("musb::doc", "planned path"), [&](QPointF c) {
            p.setPen(QPen(palette::path, 3.5));
            p.drawLine(c - QPointF(12, 0), c + QPointF(12, 0));
            p.setPen(QPen(Qt::white, 1.2));
            p.setBrush(palette::path);
            arrowHead(p, c + QPointF(3, 0), QPointF(1, 0), 15);
        });
        entry(QCoreApplication::translate("musb::doc", "searches, in order"), [&](QPointF c) {
            p.setPen(QPen(palette::path, 3));
            p.setBrush(Qt::white);
            p.drawEllipse(c, 12, 12);
            p.setFont(pixelFont(13, true));
            p.setPen(palette::path);
            p.drawText(QRectF(c - QPointF(12, 12), QSizeF(24, 24)), Qt::AlignCenter, QStringLiteral("1"));
            p.setFont(f);
        });
        entry(QCoreApplication::translate("musb::doc", "start"), [&](QPointF c) {
            p.setPen(QPen(palette::start, 4));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(c, 11, 11);
        });
        entry(QCoreApplication::translate("musb::doc", "end"), [&](QPointF c) {
            p.setPen(QPen(Qt::white, 1.5));
            p.setBrush(palette::robot);
            p.drawRect(QRectF(c - QPointF(7, 7), QSizeF(14, 14)));
        });
    }
    entry(QCoreApplication::translate("musb::doc", "robot not allowed"), [&](QPointF c) {
        const QRectF r(c - QPointF(12, 10), QSizeF(24, 20));
        p.setPen(QPen(kOutline, 1));
        p.setBrush(Qt::white);
        p.drawRect(r);
        p.setBrush(QBrush(QColor(0x55, 0x55, 0x55, 160), Qt::BDiagPattern));
        p.drawRect(r);
    });
}

void PlanRenderer::paintTimeline(QPainter &p, const Layout &l) const
{
    const Seconds t0 = m_plan->query.start;
    const Seconds span = std::max(1.0, m_plan->steps * m_plan->dt);
    const QRectF bar(l.timeline.left(), l.timeline.top() + 26, l.timeline.width(), 40);
    const auto xAt = [&](Seconds t) { return bar.left() + (t - t0) / span * bar.width(); };
    const QFont f = pixelFont(14);
    const QFontMetricsF fm(f);

    p.setFont(pixelFont(15, true));
    p.setPen(kText);
    const QString heading = QCoreApplication::translate("musb::doc", "Plan timeline");
    p.drawText(QPointF(bar.left(), l.timeline.top() + 16), heading);
    qreal kx = bar.left() + std::max<qreal>(150, QFontMetricsF(p.font()).horizontalAdvance(heading) + 24);
    p.setFont(f);
    const std::pair<QColor, const char *> keys[] = {
        {palette::drive, QT_TRANSLATE_NOOP("musb::doc", "drive")},
        {palette::search, QT_TRANSLATE_NOOP("musb::doc", "search")},
        {palette::rest, QT_TRANSLATE_NOOP("musb::doc", "rest")}};
    for (const auto &[colour, name] : keys) {
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
        p.drawRect(QRectF(kx, l.timeline.top() + 4, 16, 14));
        p.setPen(kText);
        const QString text = QCoreApplication::translate("musb::doc", name);
        p.drawText(QPointF(kx + 22, l.timeline.top() + 16), text);
        kx += 36 + fm.horizontalAdvance(text);
    }

    for (const PlanSequence &s : planSequences(*m_plan)) {
        const QRectF r(QPointF(xAt(s.start), bar.top()), QPointF(xAt(s.end), bar.bottom()));
        p.setPen(QPen(Qt::white, 1));
        p.setBrush(palette::action(s.kind));
        p.drawRect(r);
        // The room's name where it fits its bar (as the studio's timeline), else its short id.
        QString label = sequencePlace(s, m_home, *m_floor, true);
        if (fm.horizontalAdvance(label) + 6 >= r.width())
            label = sequencePlace(s, m_home, *m_floor, false);
        if (fm.horizontalAdvance(label) + 6 < r.width()) {
            p.setPen(kText);
            p.drawText(r, Qt::AlignCenter, label);
        }
    }
    p.setPen(QPen(kOutline, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(bar);

    // The time axis.
    const int tick = tickMinutes(span) * 60;
    for (Seconds t = std::ceil(t0 / tick) * tick; t <= t0 + span + 1e-6; t += tick) {
        const qreal x = xAt(t);
        p.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 7));
        const QString text = hhmm(t);
        const qreal w = fm.horizontalAdvance(text);
        p.drawText(QPointF(std::clamp(x - w / 2, bar.left(), bar.right() - w), bar.bottom() + 9 + fm.ascent()), text);
    }
    // The time shown, as the title says it.
    const qreal x = xAt(shownTime());
    p.setPen(QPen(palette::now, 2.5));
    p.drawLine(QPointF(x, bar.top() - 6), QPointF(x, bar.bottom() + 6));
}

bool writePlanImage(const PlanRenderer &renderer, const QString &path, ImageFormat format, QString *error)
{
    const QSizeF scene = renderer.sceneSize();
    const QSize size = pixelSize(scene);
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (format == ImageFormat::Png)
        return writePngImage(size, [&](QPainter &p, const QRectF &) { renderer.paint(p, QRectF(QPointF(0, 0), scene)); },
                             path, error);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return fail(file.errorString());
    if (format == ImageFormat::Svg) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(size);
        svg.setViewBox(QRectF(QPointF(0, 0), scene));
        svg.setTitle(QCoreApplication::translate("musb::doc", "M-USB plan"));
        svg.setDescription(QCoreApplication::translate("musb::doc", "The robot's search plan, drawn by M-USB"));
        QPainter p;
        if (!p.begin(&svg))
            return fail(QStringLiteral("cannot write the SVG image"));
        renderer.paint(p, QRectF(QPointF(0, 0), scene));
        p.end();
    } else {
        // A building drawn whole: a page per level (SPEC §14), each page its own size.
        std::vector<PlanRenderer> pages{renderer};
        if (renderer.level() < 0 && renderer.levelCount() > 1) {
            pages.clear();
            for (int level = 0; level < renderer.levelCount(); ++level) {
                pages.push_back(renderer);
                pages.back().setLevel(level);
            }
        }
        QPdfWriter pdf(&file);
        pdf.setPageSize(QPageSize(pages.front().sceneSize() * 0.5, QPageSize::Point)); // 1600 units → 800 pt wide
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setTitle(QCoreApplication::translate("musb::doc", "M-USB plan"));
        QPainter p;
        if (!p.begin(&pdf))
            return fail(QStringLiteral("cannot write the PDF"));
        for (size_t i = 0; i < pages.size(); ++i) {
            if (i > 0) {
                pdf.setPageSize(QPageSize(pages[i].sceneSize() * 0.5, QPageSize::Point));
                pdf.newPage();
            }
            pages[i].paint(p, QRectF(0, 0, pdf.width(), pdf.height()));
        }
        p.end();
    }
    return file.error() == QFileDevice::NoError || fail(file.errorString());
}

} // namespace musb::doc
