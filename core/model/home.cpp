#include "model/home.h"
#include "model/recurrence.h"

#include <algorithm>
#include <cstdlib>

namespace musb {

bool recursOn(const ScheduleItem &item, Weekday w)
{
    return !item.date && (item.days.empty() || std::find(item.days.begin(), item.days.end(), w) != item.days.end());
}

bool ScheduleItem::appliesOn(const Date &d) const
{
    return date ? *date == d : recursOn(*this, d.weekday());
}

bool Resident::isAbsentOn(const Date &d) const
{
    return std::any_of(absent.begin(), absent.end(),
                       [&](const Absence &a) { return a.from <= d && d <= a.to; });
}

std::vector<ScheduleItem> Resident::itemsOn(const Date &d) const
{
    std::vector<ScheduleItem> items;
    for (const ScheduleItem &item : schedule)
        if (item.appliesOn(d))
            items.push_back(item);
    std::stable_sort(items.begin(), items.end(),
                     [](const ScheduleItem &x, const ScheduleItem &y) { return x.start < y.start; });
    return items;
}

const char *detectionSourceName(DetectionSource source)
{
    return source == DetectionSource::Staff ? "staff" : "robot";
}

std::optional<DetectionSource> parseDetectionSource(const std::string &name)
{
    if (name == "robot")
        return DetectionSource::Robot;
    if (name == "staff")
        return DetectionSource::Staff;
    return std::nullopt;
}

const Region *Home::findRegion(const std::string &id) const
{
    const int i = regionIndex(id);
    return i < 0 ? nullptr : &regions[static_cast<size_t>(i)];
}

const RoomClass *Home::findClass(const std::string &id) const
{
    for (const RoomClass &c : classes)
        if (c.id == id)
            return &c;
    return nullptr;
}

const Resident *Home::findResident(const std::string &id) const
{
    const int i = residentIndex(id);
    return i < 0 ? nullptr : &residents[static_cast<size_t>(i)];
}

int Home::regionIndex(const std::string &id) const
{
    for (size_t i = 0; i < regions.size(); ++i)
        if (regions[i].id == id)
            return static_cast<int>(i);
    return -1;
}

int Home::residentIndex(const std::string &id) const
{
    for (size_t i = 0; i < residents.size(); ++i)
        if (residents[i].id == id)
            return static_cast<int>(i);
    return -1;
}

bool Connector::outOfServiceAt(Seconds t) const
{
    return std::any_of(outOfService.begin(), outOfService.end(), [t](const TimeWindow &w) { return w.contains(t); });
}

Real Connector::fixedSeconds(int fromLevel, int toLevel) const
{
    const int flights = std::abs(toLevel - fromLevel);
    return isLift() ? 2 * doorSeconds + rideSecondsPerLevel * flights : seconds * flights;
}

Real Connector::expectedSeconds(int fromLevel, int toLevel) const
{
    return fixedSeconds(fromLevel, toLevel) + (isLift() ? meanWaitSeconds : 0);
}

std::string Home::firstLevelId() const
{
    return levels.empty() ? std::string("L0") : levels.front().id;
}

int Home::levelIndex(const std::string &id) const
{
    if (id.empty())
        return 0;
    if (levels.empty())
        return id == "L0" ? 0 : -1;
    for (size_t i = 0; i < levels.size(); ++i)
        if (levels[i].id == id)
            return static_cast<int>(i);
    return -1;
}

std::string Home::levelName(int index) const
{
    if (index < 0 || index >= static_cast<int>(levels.size()))
        return index == 0 ? firstLevelId() : std::string();
    const Level &l = levels[static_cast<size_t>(index)];
    return l.name.empty() ? l.id : l.name;
}

const Connector *Home::findConnector(const std::string &id) const
{
    for (const Connector &c : connectors)
        if (c.id == id)
            return &c;
    return nullptr;
}

} // namespace musb
