#include "editordocument.h"

#include "planner/learnedbehaviour.h"
#include "planner/validation.h"

#include <QElapsedTimer>
#include <QFileInfo>

#include <set>

namespace musb::doc {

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
    setLocation(location);
    m_undo.setClean();
    emitChange(ChangeEvent::Kind::Reset);
    emit modifiedChanged(false);
}

void EditorDocument::setLocation(const HomeLocation &location)
{
    const QString before = filePath();
    m_location = location;
    if (filePath() != before)
        emit filePathChanged(filePath());
}

void EditorDocument::setFilePath(const QString &path)
{
    setLocation(path.isEmpty() ? HomeLocation() : HomeLocation::file(path));
}

std::shared_ptr<const musb::LearnedBehaviour> EditorDocument::learnedBehaviour() const
{
    return m_learned && m_learned->regionCount() == static_cast<int>(m_doc.home.regions.size()) ? m_learned : nullptr;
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
    if (milliseconds)
        *milliseconds = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    return issues;
}

void EditorDocument::setRegion(int index, musb::Region region)
{
    auto &slot = m_doc.home.regions.at(static_cast<size_t>(index));
    if (slot.id != region.id)
        renameExtraKey(QString::fromStdString(slot.id), QString::fromStdString(region.id));
    slot = std::move(region);
    emitChange(ChangeEvent::Kind::RegionChanged, index);
}

void EditorDocument::insertRegion(int index, musb::Region region)
{
    auto &regions = m_doc.home.regions;
    regions.insert(regions.begin() + index, std::move(region));
    emitChange(ChangeEvent::Kind::RegionInserted, index);
}

musb::Region EditorDocument::takeRegion(int index)
{
    auto &regions = m_doc.home.regions;
    musb::Region region = std::move(regions.at(static_cast<size_t>(index)));
    regions.erase(regions.begin() + index);
    emitChange(ChangeEvent::Kind::RegionRemoved, index);
    return region;
}

void EditorDocument::setDoorway(int index, musb::Doorway doorway)
{
    auto &slot = m_doc.home.doorways.at(static_cast<size_t>(index));
    if (slot.id != doorway.id)
        renameExtraKey(QString::fromStdString(slot.id), QString::fromStdString(doorway.id));
    slot = std::move(doorway);
    emitChange(ChangeEvent::Kind::DoorwayChanged, index);
}

void EditorDocument::insertDoorway(int index, musb::Doorway doorway)
{
    auto &doors = m_doc.home.doorways;
    doors.insert(doors.begin() + index, std::move(doorway));
    emitChange(ChangeEvent::Kind::DoorwayInserted, index);
}

musb::Doorway EditorDocument::takeDoorway(int index)
{
    auto &doors = m_doc.home.doorways;
    musb::Doorway doorway = std::move(doors.at(static_cast<size_t>(index)));
    doors.erase(doors.begin() + index);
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
    auto &slot = m_doc.home.residents.at(static_cast<size_t>(index));
    if (slot.id != resident.id)
        m_doc.renameResidentExtras(QString::fromStdString(slot.id),
                                   QString::fromStdString(resident.id));
    slot = std::move(resident);
    emitChange(ChangeEvent::Kind::ResidentChanged, index);
}

void EditorDocument::insertResident(int index, musb::Resident resident)
{
    auto &residents = m_doc.home.residents;
    residents.insert(residents.begin() + index, std::move(resident));
    emitChange(ChangeEvent::Kind::ResidentInserted, index);
}

musb::Resident EditorDocument::takeResident(int index)
{
    auto &residents = m_doc.home.residents;
    musb::Resident resident = std::move(residents.at(static_cast<size_t>(index)));
    residents.erase(residents.begin() + index);
    emitChange(ChangeEvent::Kind::ResidentRemoved, index);
    return resident;
}

void EditorDocument::setHome(musb::Home home)
{
    m_doc.home = std::move(home);
    emitChange(ChangeEvent::Kind::Reset);
}

void EditorDocument::setContent(HomeDocument document)
{
    m_doc = std::move(document);
    emitChange(ChangeEvent::Kind::Reset);
}

void EditorDocument::setMapPath(const QString &path)
{
    m_doc.mapPath = path;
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
