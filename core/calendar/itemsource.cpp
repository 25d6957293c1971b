#include "itemsource.h"

#include <QCryptographicHash>

namespace musb::calendar {

namespace {

const QLatin1String kSourceMember("source");

QString hashedUid(const std::string &resident, const QByteArray &content)
{
    const QByteArray hash = QCryptographicHash::hash(content, QCryptographicHash::Sha1).toHex().left(16);
    return QStringLiteral("musb-%1-%2").arg(QString::fromStdString(resident), QString::fromLatin1(hash));
}

} // namespace

ItemSource sourceOf(const QJsonObject &extra)
{
    const QJsonObject s = extra.value(kSourceMember).toObject();
    return {s.value(QLatin1String("file")).toString(), s.value(QLatin1String("uid")).toString()};
}

QJsonObject withSource(QJsonObject extra, const ItemSource &source)
{
    if (source.isEmpty())
        extra.remove(kSourceMember);
    else
        extra.insert(kSourceMember, QJsonObject{{QLatin1String("file"), source.file}, {QLatin1String("uid"), source.uid}});
    return extra;
}

QString contentUid(const std::string &resident, const ScheduleItem &item)
{
    std::string text = resident + '\n' + std::to_string(item.start) + '\n' + std::to_string(item.end) + '\n'
                       + item.region + '\n' + (item.available ? "1" : "0") + '\n' + item.title + '\n';
    for (const Weekday d : item.days)
        text += weekdayName(d);
    if (item.date)
        text += item.date->toString();
    return hashedUid(resident, QByteArray::fromStdString(text));
}

QString contentUid(const std::string &resident, const Absence &absence)
{
    return hashedUid(resident, QByteArray::fromStdString("absent\n" + resident + '\n' + absence.from.toString() + '\n'
                                                         + absence.to.toString() + '\n' + absence.reason));
}

} // namespace musb::calendar
