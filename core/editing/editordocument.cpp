#include "editing/editordocument.h"

#include "document/mapunderlay.h"
#include "planning/learnedbehaviour.h"
#include "model/validation.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>

#include <map>

#include <set>
#include <vector>

namespace musb::doc {

namespace {

// The document's lists (regions, doorways, residents) change through these three: one reading of
// "replace, insert, take the item at index" for every kind.

/// Replaces items[index] by item; rename(old id, new id) first when the id changes (its extras move).
template <class T, class Rename>
void replaceAt(std::vector<T> &items, int index, T item, Rename rename)
{
    T &slot = items.at(static_cast<size_t>(index));
    if (slot.id != item.id)
        rename(QString::fromStdString(slot.id), QString::fromStdString(item.id));
    slot = std::move(item);
}

template <class T>
void insertAt(std::vector<T> &items, int index, T item)
{
    items.insert(items.begin() + index, std::move(item));
}

template <class T>
T takeAt(std::vector<T> &items, int index)
{
    T item = std::move(items.at(static_cast<size_t>(index)));
    items.erase(items.begin() + index);
    return item;
}

} // namespace

EditorDocument::EditorDocument(QObject *parent)
    : EditorDocument(HomeDocument{}, parent)
{}

EditorDocument::EditorDocument(HomeDocument document, QObject *parent)
    : QObject(parent)
    , m_doc(std::move(document))
{
    connect(&m_undo, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

void EditorDocument::reset(HomeDocument document, const QString &filePath)
{
    reset(std::move(document), filePath.isEmpty() ? HomeLocation() : HomeLocation::file(filePath));
}

void EditorDocument::reset(HomeDocument document, const HomeLocation &location)
{
    m_undo.clear();
    m_doc = std::move(document);
    m_learned.reset();
    m_mapIssues.reset();
    setLocation(location);
    m_undo.setClean();
    emitChange(ChangeEvent::Kind::Reset);
    emit modifiedChanged(false);
}

void EditorDocument::setLocation(const HomeLocation &location)
{
    const QString before = filePath();
    m_location = location;
    if (filePath() != before) {
        m_mapIssues.reset(); // a relative musb.map now means another file
        emit filePathChanged(filePath());
    }
}

void EditorDocument::setFilePath(const QString &path)
{
    setLocation(path.isEmpty() ? HomeLocation() : HomeLocation::file(path));
}

std::shared_ptr<const musb::LearnedBehaviour> EditorDocument::learnedBehaviour() const
{
    return m_learned && m_learned->covers(m_doc.home) ? m_learned : nullptr;
}

QString EditorDocument::displayName() const
{
    if (!filePath().isEmpty())
        return QFileInfo(filePath()).fileName();
    if (!m_doc.home.name.empty())
        return QString::fromStdString(m_doc.home.name);
    return tr("Untitled home");
}

int EditorDocument::regionIndex(const QString &id) const
{
    return m_doc.home.regionIndex(id.toStdString());
}

int EditorDocument::doorwayIndex(const QString &id) const
{
    const std::string key = id.toStdString();
    const auto &doors = m_doc.home.doorways;
    for (size_t i = 0; i < doors.size(); ++i)
        if (doors[i].id == key)
            return static_cast<int>(i);
    return -1;
}

int EditorDocument::residentIndex(const QString &id) const
{
    return m_doc.home.residentIndex(id.toStdString());
}

int EditorDocument::classIndex(const QString &id) const
{
    const std::string key = id.toStdString();
    const auto &classes = m_doc.home.classes;
    for (size_t i = 0; i < classes.size(); ++i)
        if (classes[i].id == key)
            return static_cast<int>(i);
    return -1;
}

namespace {

QString firstFreeId(const QString &prefix, const std::set<std::string> &used)
{
    for (int n = 1;; ++n) {
        const QString id = prefix + QString::number(n);
        if (!used.count(id.toStdString()))
            return id;
    }
}

} // namespace

QString EditorDocument::uniqueFeatureId(const QString &prefix) const
{
    // Regions and doorways are features of one FeatureCollection: their ids share one space.
    std::set<std::string> used;
    for (const auto &r : m_doc.home.regions)
        used.insert(r.id);
    for (const auto &d : m_doc.home.doorways)
        used.insert(d.id);
    for (const auto &c : m_doc.home.connectors)
        used.insert(c.id);
    return firstFreeId(prefix, used);
}

QString EditorDocument::uniqueResidentId(const QString &prefix) const
{
    std::set<std::string> used;
    for (const auto &r : m_doc.home.residents)
        used.insert(r.id);
    return firstFreeId(prefix, used);
}

QString EditorDocument::uniqueRegionName(const QString &pattern, int preferred) const
{
    std::set<QString> used;
    for (const auto &r : m_doc.home.regions)
        used.insert(QString::fromStdString(r.name).trimmed().toCaseFolded());
    auto free = [&](int n) { return !used.count(pattern.arg(n).trimmed().toCaseFolded()); };
    if (preferred >= 1 && free(preferred))
        return pattern.arg(preferred);
    for (int n = 1;; ++n)
        if (free(n))
            return pattern.arg(n);
}

QString EditorDocument::newRoomName(const QString &pattern, int preferred) const
{
    static const QRegularExpression numbered(QStringLiteral(R"(^(\S.*?)\s+(\d+)$)"));
    std::map<QString, std::pair<int, int>> prefixes; // word → (rooms, highest number)
    for (const auto &r : m_doc.home.regions) {
        const QRegularExpressionMatch m = numbered.match(QString::fromStdString(r.name).trimmed());
        if (!m.hasMatch())
            continue;
        auto &[rooms, highest] = prefixes[m.captured(1)];
        ++rooms;
        highest = std::max(highest, m.captured(2).toInt());
    }
    const auto most = std::max_element(prefixes.begin(), prefixes.end(),
                                       [](const auto &a, const auto &b) { return a.second.first < b.second.first; });
    if (most == prefixes.end())
        return uniqueRegionName(pattern, preferred);
    return uniqueRegionName(most->first + QStringLiteral(" %1"), most->second.second + 1);
}

QString EditorDocument::uniqueClassId(const QString &prefix) const
{
    std::set<std::string> used;
    for (const auto &c : m_doc.home.classes)
        used.insert(c.id);
    return firstFreeId(prefix, used);
}

musb::Issues EditorDocument::validate(double *milliseconds) const
{
    QElapsedTimer timer;
    timer.start();
    musb::Issues issues = musb::validate(m_doc.home);
    if (!m_mapIssues)
        m_mapIssues = checkMap(m_doc, filePath());
    issues.insert(issues.end(), m_mapIssues->begin(), m_mapIssues->end());
    if (milliseconds)
        *milliseconds = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    return issues;
}

void EditorDocument::setRegion(int index, musb::Region region)
{
    replaceAt(m_doc.home.regions, index, std::move(region),
              [this](const QString &from, const QString &to) { renameExtraKey(from, to); });
    emitChange(ChangeEvent::Kind::RegionChanged, index);
}

void EditorDocument::insertRegion(int index, musb::Region region)
{
    insertAt(m_doc.home.regions, index, std::move(region));
    emitChange(ChangeEvent::Kind::RegionInserted, index);
}

musb::Region EditorDocument::takeRegion(int index)
{
    musb::Region region = takeAt(m_doc.home.regions, index);
    emitChange(ChangeEvent::Kind::RegionRemoved, index);
    return region;
}

void EditorDocument::setDoorway(int index, musb::Doorway doorway)
{
    replaceAt(m_doc.home.doorways, index, std::move(doorway),
              [this](const QString &from, const QString &to) { renameExtraKey(from, to); });
    emitChange(ChangeEvent::Kind::DoorwayChanged, index);
}

void EditorDocument::insertDoorway(int index, musb::Doorway doorway)
{
    insertAt(m_doc.home.doorways, index, std::move(doorway));
    emitChange(ChangeEvent::Kind::DoorwayInserted, index);
}

musb::Doorway EditorDocument::takeDoorway(int index)
{
    musb::Doorway doorway = takeAt(m_doc.home.doorways, index);
    emitChange(ChangeEvent::Kind::DoorwayRemoved, index);
    return doorway;
}

void EditorDocument::setClasses(std::vector<musb::RoomClass> classes, musb::Real ownRoomWeight)
{
    m_doc.home.classes = std::move(classes);
    m_doc.home.ownRoomWeight = ownRoomWeight;
    emitChange(ChangeEvent::Kind::ClassesChanged);
}

void EditorDocument::setResident(int index, musb::Resident resident)
{
    replaceAt(m_doc.home.residents, index, std::move(resident),
              [this](const QString &from, const QString &to) { m_doc.renameResidentExtras(from, to); });
    emitChange(ChangeEvent::Kind::ResidentChanged, index);
}

void EditorDocument::insertResident(int index, musb::Resident resident)
{
    insertAt(m_doc.home.residents, index, std::move(resident));
    emitChange(ChangeEvent::Kind::ResidentInserted, index);
}

musb::Resident EditorDocument::takeResident(int index)
{
    musb::Resident resident = takeAt(m_doc.home.residents, index);
    emitChange(ChangeEvent::Kind::ResidentRemoved, index);
    return resident;
}

void EditorDocument::setHome(musb::Home home, ChangeEvent::Kind kind)
{
    m_doc.home = std::move(home);
    emitChange(kind);
}

void EditorDocument::setConnectors(std::vector<musb::Connector> connectors)
{
    m_doc.home.connectors = std::move(connectors);
    emitChange(ChangeEvent::Kind::ConnectorsChanged);
}

void EditorDocument::setContent(HomeDocument document)
{
    m_doc = std::move(document);
    emitChange(ChangeEvent::Kind::Reset);
}

void EditorDocument::setMapUnderlay(const QString &path, std::optional<MapUnderlay> map)
{
    m_doc.mapPath = path;
    m_doc.map = std::move(map);
    m_mapIssues.reset();
    emitChange(ChangeEvent::Kind::MapChanged);
}

void EditorDocument::setLevelMaps(QHash<QString, MapUnderlay> maps)
{
    m_doc.levelMaps = std::move(maps);
    m_mapIssues.reset();
    emitChange(ChangeEvent::Kind::MapChanged);
}

void EditorDocument::adoptPlacedMaps(const HomeDocument &saved)
{
    bool changed = m_doc.mapPath != saved.mapPath || m_doc.map || !m_doc.levelMaps.isEmpty();
    m_doc.mapPath = saved.mapPath;
    m_doc.map.reset();
    m_doc.levelMaps.clear();
    for (size_t i = 0; i < m_doc.home.levels.size() && i < saved.home.levels.size(); ++i) {
        changed = changed || m_doc.home.levels[i].map != saved.home.levels[i].map;
        m_doc.home.levels[i].map = saved.home.levels[i].map;
    }
    if (!changed)
        return; // a save that moved no map: nothing to draw again
    m_mapIssues.reset();
    emitChange(ChangeEvent::Kind::MapChanged);
}

void EditorDocument::renameExtraKey(const QString &from, const QString &to)
{
    m_doc.renameFeatureExtras(from, to);
}

QString EditorDocument::scheduleKey(int resident, int index) const
{
    return QString::fromStdString(m_doc.home.residents.at(static_cast<size_t>(resident)).id)
           + QLatin1Char('#') + QString::number(index);
}

void EditorDocument::insertScheduleItem(int resident, int index, musb::ScheduleItem item,
                                        QJsonObject extra)
{
    auto &schedule = m_doc.home.residents.at(static_cast<size_t>(resident)).schedule;
    auto &extras = m_doc.extraScheduleItem;
    for (int i = static_cast<int>(schedule.size()) - 1; i >= index; --i)
        if (extras.contains(scheduleKey(resident, i)))
            extras.insert(scheduleKey(resident, i + 1), extras.take(scheduleKey(resident, i)));
    schedule.insert(schedule.begin() + index, std::move(item));
    if (!extra.isEmpty())
        extras.insert(scheduleKey(resident, index), extra);
    emitChange(ChangeEvent::Kind::ResidentChanged, resident);
}

std::pair<musb::ScheduleItem, QJsonObject> EditorDocument::takeScheduleItem(int resident, int index)
{
    auto &schedule = m_doc.home.residents.at(static_cast<size_t>(resident)).schedule;
    auto &extras = m_doc.extraScheduleItem;
    std::pair<musb::ScheduleItem, QJsonObject> taken{schedule.at(static_cast<size_t>(index)),
                                                     extras.take(scheduleKey(resident, index))};
    const int count = static_cast<int>(schedule.size());
    for (int i = index + 1; i < count; ++i)
        if (extras.contains(scheduleKey(resident, i)))
            extras.insert(scheduleKey(resident, i - 1), extras.take(scheduleKey(resident, i)));
    schedule.erase(schedule.begin() + index);
    emitChange(ChangeEvent::Kind::ResidentChanged, resident);
    return taken;
}

void EditorDocument::setScheduleItem(int resident, int index, musb::ScheduleItem item)
{
    m_doc.home.residents.at(static_cast<size_t>(resident)).schedule.at(static_cast<size_t>(index))
        = std::move(item);
    emitChange(ChangeEvent::Kind::ResidentChanged, resident);
}

void EditorDocument::emitChange(ChangeEvent::Kind kind, int index)
{
    emit changed(ChangeEvent{kind, index});
}

} // namespace musb::doc
