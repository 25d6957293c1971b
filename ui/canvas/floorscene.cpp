#include "floorscene.h"

#include "connectoritem.h"
#include "doorwayitem.h"
#include "shownlevel.h"
#include "regionitem.h"

#include "editing/editordocument.h"
#include "document/navmap.h"

#include <QGraphicsPixmapItem>

#include <cmath>

namespace musb::ui {

FloorScene::FloorScene(doc::EditorDocument *document, QObject *parent)
    : QGraphicsScene(parent)
    , m_doc(document)
{
    setBackgroundBrush(QColor(246, 246, 242));
    setItemIndexMethod(QGraphicsScene::BspTreeIndex);
    connect(m_doc, &doc::EditorDocument::changed, this, &FloorScene::onChanged);
    rebuild();
}

void FloorScene::onChanged(const doc::ChangeEvent &event)
{
    using Kind = doc::ChangeEvent::Kind;
    switch (event.kind) {
    case Kind::RegionChanged:
        syncRegion(event.index);
        break;
    case Kind::DoorwayChanged:
        syncDoorway(event.index);
        break;
    case Kind::ResidentChanged:
    case Kind::ResidentInserted:
    case Kind::ResidentRemoved:
    case Kind::ClassesChanged:
        for (size_t i = 0; i < m_regions.size(); ++i)
            syncRegion(static_cast<int>(i));
        break;
    case Kind::HomeChanged:
    case Kind::MapChanged:
        break;
    case Kind::ConnectorsChanged:
        rebuildConnectors();
        break;
    default:
        rebuild();
    }
}

void FloorScene::rebuild()
{
    for (RegionItem *item : m_regions)
        delete item;
    for (DoorwayItem *item : m_doorways)
        delete item;
    m_regions.clear();
    m_doorways.clear();
    const musb::Home &home = m_doc->home();
    for (size_t i = 0; i < home.regions.size(); ++i) {
        m_regions.push_back(new RegionItem);
        addItem(m_regions.back());
        syncRegion(static_cast<int>(i));
    }
    for (size_t i = 0; i < home.doorways.size(); ++i) {
        m_doorways.push_back(new DoorwayItem);
        addItem(m_doorways.back());
        syncDoorway(static_cast<int>(i));
    }
    const int level = std::clamp(m_level, 0, home.levelCount() - 1);
    const bool levelChanged = level != m_level;
    m_level = level;
    rebuildConnectors();
    showLevel();
    // Forget selected ids that no longer exist.
    QSet<QString> regions, doorways;
    for (const QString &id : std::as_const(m_selRegions))
        if (m_doc->regionIndex(id) >= 0)
            regions.insert(id);
    for (const QString &id : std::as_const(m_selDoorways))
        if (m_doc->doorwayIndex(id) >= 0)
            doorways.insert(id);
    const bool changed = regions != m_selRegions || doorways != m_selDoorways;
    m_selRegions = regions;
    m_selDoorways = doorways;
    applySelectionAndIssues();
    const QRectF bounds = floorBounds();
    const double margin = std::max(50.0, std::max(bounds.width(), bounds.height()));
    setSceneRect(bounds.adjusted(-margin, -margin, margin, margin));
    if (changed)
        emit featureSelectionChanged();
    if (levelChanged)
        emit currentLevelChanged(m_level);
}

std::string FloorScene::currentLevelId() const
{
    return levelIdFor(m_doc->home(), m_level);
}

void FloorScene::setCurrentLevel(int level)
{
    level = std::clamp(level, 0, m_doc->home().levelCount() - 1);
    if (level == m_level)
        return;
    m_level = level;
    showLevel();
    clearFeatureSelection();
    emit currentLevelChanged(m_level);
}

void FloorScene::setOnionSkin(bool shown)
{
    if (m_onion == shown)
        return;
    m_onion = shown;
    showLevel();
}

// Only the current level's rooms, doors and stops are drawn and edited; with the onion skin the
// other levels' rooms lie faintly underneath.
void FloorScene::showLevel()
{
    const musb::Home &home = m_doc->home();
    for (size_t i = 0; i < m_regions.size(); ++i) {
        const bool here = shownLevel(home, home.regions[i].level, m_level);
        m_regions[i]->setGhost(!here);
        m_regions[i]->setVisible(here || m_onion);
    }
    for (size_t i = 0; i < m_doorways.size(); ++i)
        m_doorways[i]->setVisible(shownLevel(home, home.doorways[i].level, m_level));
    for (ConnectorItem *item : m_connectors)
        item->setVisible(item->level() == m_level);
}

void FloorScene::rebuildConnectors()
{
    for (ConnectorItem *item : m_connectors)
        delete item;
    m_connectors.clear();
    const musb::Home &home = m_doc->home();
    for (const musb::Connector &c : home.connectors)
        for (size_t s = 0; s < c.stops.size(); ++s) {
            auto *item = new ConnectorItem;
            item->sync(home, c, static_cast<int>(s));
            item->setVisible(item->level() == m_level);
            addItem(item);
            m_connectors.push_back(item);
        }
}

std::vector<ConnectorItem *> FloorScene::connectorItems() const
{
    std::vector<ConnectorItem *> shown;
    for (ConnectorItem *item : m_connectors)
        if (item->level() == m_level)
            shown.push_back(item);
    return shown;
}

QString FloorScene::subtitleFor(const std::string &regionId) const
{
    return roomSubtitle(m_doc->home(), regionId);
}

QString FloorScene::roomSubtitle(const musb::Home &home, const std::string &regionId)
{
    QStringList who;
    for (const musb::Resident &r : home.residents)
        if (r.room == regionId)
            who << QString::fromStdString(r.name);
    return who.join(QStringLiteral(", "));
}

void FloorScene::syncRegion(int index)
{
    const musb::Region &region = m_doc->home().regions.at(static_cast<size_t>(index));
    RegionItem *item = m_regions.at(static_cast<size_t>(index));
    const QString oldId = item->regionId();
    item->sync(region, classColor(QString::fromStdString(region.classId)), subtitleFor(region.id));
    item->setOverlayFill(m_overlay.value(item->regionId()));
    const bool here = shownLevel(m_doc->home(), region.level, m_level);
    item->setGhost(!here);
    item->setVisible(here || m_onion);
    if (oldId != item->regionId())
        applySelectionAndIssues();
}

void FloorScene::syncDoorway(int index)
{
    const musb::Doorway &door = m_doc->home().doorways.at(static_cast<size_t>(index));
    DoorwayItem *item = m_doorways.at(static_cast<size_t>(index));
    item->sync(door);
    item->setVisible(shownLevel(m_doc->home(), door.level, m_level));
}

int FloorScene::regionAt(QPointF p) const
{
    for (int i = static_cast<int>(m_regions.size()) - 1; i >= 0; --i)
        if (!m_regions[static_cast<size_t>(i)]->isGhost() && m_regions[static_cast<size_t>(i)]->isVisible()
            && m_regions[static_cast<size_t>(i)]->contains(p))
            return i;
    return -1;
}

int FloorScene::doorwayNear(QPointF p, double tolerance) const
{
    int best = -1;
    double bestDistance = tolerance;
    for (size_t i = 0; i < m_doorways.size(); ++i) {
        if (!m_doorways[i]->isVisible())
            continue;
        const QLineF l = m_doorways[i]->line();
        const QPointF d = l.p2() - l.p1();
        const double len2 = QPointF::dotProduct(d, d);
        const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - l.p1(), d) / len2, 0.0, 1.0) : 0;
        const QPointF c = l.p1() + t * d;
        const double dist = std::hypot(p.x() - c.x(), p.y() - c.y());
        if (dist < bestDistance) {
            bestDistance = dist;
            best = static_cast<int>(i);
        }
    }
    return best;
}

QRectF FloorScene::floorBounds() const
{
    QRectF bounds;
    for (const RegionItem *item : m_regions)
        if (!item->isGhost())
            bounds = bounds.united(item->polygon().boundingRect());
    if (m_underlay)
        bounds = bounds.united(m_underlay->sceneBoundingRect());
    return bounds.isNull() ? QRectF(0, 0, 20, 15) : bounds;
}

QColor FloorScene::classColor(const QString &classId) const
{
    const int index = m_doc->classIndex(classId);
    if (index >= 0) {
        const QString explicitColor = QString::fromStdString(m_doc->home().classes[static_cast<size_t>(index)].color);
        if (QColor::isValidColorName(explicitColor))
            return QColor::fromString(explicitColor);
    }
    static const QHash<QString, QColor> known = {
        {QStringLiteral("private"), QColor(250, 236, 180)},  {QStringLiteral("corridor"), QColor(222, 222, 222)},
        {QStringLiteral("common"), QColor(190, 226, 190)},   {QStringLiteral("dining"), QColor(250, 205, 160)},
        {QStringLiteral("garden"), QColor(170, 215, 140)},   {QStringLiteral("shower"), QColor(180, 215, 240)},
        {QStringLiteral("nurse"), QColor(230, 190, 220)},    {QStringLiteral("visit"), QColor(210, 200, 240)},
    };
    if (known.contains(classId))
        return known.value(classId);
    static const QColor palette[] = {QColor(200, 220, 250), QColor(240, 210, 200), QColor(210, 240, 220),
                                     QColor(245, 225, 245), QColor(230, 230, 190), QColor(200, 235, 235)};
    return palette[qHash(classId) % std::size(palette)];
}

namespace {

/// The indices of the items whose id (item->*id()) is selected.
template <class Item>
std::vector<int> selectedIndices(const std::vector<Item *> &items, const QSet<QString> &selected,
                                 QString (Item::*id)() const)
{
    std::vector<int> out;
    for (size_t i = 0; i < items.size(); ++i)
        if (selected.contains((items[i]->*id)()))
            out.push_back(static_cast<int>(i));
    return out;
}

} // namespace

std::vector<int> FloorScene::selectedRegionIndices() const
{
    return selectedIndices(m_regions, m_selRegions, &RegionItem::regionId);
}

std::vector<int> FloorScene::selectedDoorwayIndices() const
{
    return selectedIndices(m_doorways, m_selDoorways, &DoorwayItem::doorwayId);
}

void FloorScene::setSelection(const QSet<QString> &regions, const QSet<QString> &doorways)
{
    if (regions == m_selRegions && doorways == m_selDoorways)
        return;
    m_selRegions = regions;
    m_selDoorways = doorways;
    applySelectionAndIssues();
    emit featureSelectionChanged();
}

void FloorScene::setIssues(const musb::Issues &issues)
{
    m_issues.clear();
    for (const musb::Issue &issue : issues) {
        const QString id = QString::fromStdString(issue.feature);
        if (!m_issues.contains(id) || issue.isError())
            m_issues.insert(id, issue.severity);
    }
    applySelectionAndIssues();
}

void FloorScene::applySelectionAndIssues()
{
    auto problemOf = [&](const QString &id) {
        const auto it = m_issues.constFind(id);
        if (it == m_issues.constEnd())
            return 0;
        return *it == musb::Issue::Severity::Error ? 2 : 1;
    };
    for (RegionItem *item : m_regions) {
        item->setSelectedState(m_selRegions.contains(item->regionId()));
        item->setProblem(static_cast<RegionItem::Problem>(problemOf(item->regionId())));
    }
    for (DoorwayItem *item : m_doorways) {
        item->setSelectedState(m_selDoorways.contains(item->doorwayId()));
        item->setProblem(static_cast<DoorwayItem::Problem>(problemOf(item->doorwayId())));
    }
}

void FloorScene::setRegionOverlay(const QHash<QString, QColor> &fills)
{
    m_overlay = fills;
    for (RegionItem *item : m_regions)
        item->setOverlayFill(m_overlay.value(item->regionId()));
}

void FloorScene::setUnderlay(const doc::NavMap *map)
{
    delete m_underlay;
    m_underlay = nullptr;
    if (!map)
        return;
    m_underlay = new QGraphicsPixmapItem(QPixmap::fromImage(map->image));
    m_underlay->setTransform(map->pixelToWorld());
    m_underlay->setTransformationMode(Qt::FastTransformation);
    m_underlay->setZValue(-100);
    m_underlay->setOpacity(m_underlayOpacity);
    m_underlay->setAcceptedMouseButtons(Qt::NoButton);
    addItem(m_underlay);
}

void FloorScene::setUnderlayOpacity(double opacity)
{
    m_underlayOpacity = opacity;
    if (m_underlay)
        m_underlay->setOpacity(opacity);
}

} // namespace musb::ui
