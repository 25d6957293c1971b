#include "model/home.h"
#include "model/recurrence.h"

#include <algorithm>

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

} // namespace musb
