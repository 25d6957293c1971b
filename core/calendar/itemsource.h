#pragma once
// Where an imported schedule item or absence came from (file and UID), kept in its unknown
// members as "source": {"file", "uid"} so that it survives the home file and the database.

#include "model/home.h"

#include <QJsonObject>
#include <QString>

namespace musb::calendar {

/// The file (name without folder) and calendar UID an item was imported from.
struct ItemSource final
{
    QString file;
    QString uid;

    bool isEmpty() const { return uid.isEmpty(); }
    friend bool operator==(const ItemSource &, const ItemSource &) = default;
};

ItemSource sourceOf(const QJsonObject &extra);
/// extra with its "source" member set (or removed for an empty source).
QJsonObject withSource(QJsonObject extra, const ItemSource &source);

/// A UID made of what an item says (resident, times, place, title, recurrence), for exports of
/// items typed by hand: the same item gets the same UID in every export.
QString contentUid(const std::string &resident, const ScheduleItem &item);
QString contentUid(const std::string &resident, const Absence &absence);

} // namespace musb::calendar
