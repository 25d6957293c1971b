#include "homedocument.h"

#include "model/homecompare.h"

#include <QJsonDocument>

namespace musb::doc {

namespace {

void moveKey(QHash<QString, QJsonObject> &hash, const QString &from, const QString &to)
{
    if (hash.contains(from))
        hash.insert(to, hash.take(from));
}

/// Moves "from#i" to "to#i" for every i.
void moveIndexed(QHash<QString, QJsonObject> &hash, const QString &from, const QString &to)
{
    const QString prefix = from + QLatin1Char('#');
    QHash<QString, QJsonObject> moved;
    for (auto it = hash.begin(); it != hash.end();) {
        if (it.key().startsWith(prefix)) {
            moved.insert(to + it.key().mid(from.size()), it.value());
            it = hash.erase(it);
        } else {
            ++it;
        }
    }
    hash.insert(moved);
}

} // namespace

void HomeDocument::renameFeatureExtras(const QString &from, const QString &to)
{
    if (from == to)
        return;
    moveKey(extraFeature, from, to);
    moveKey(extraFeatureProperties, from, to);
    moveKey(extraGeometry, from, to);
    moveIndexed(extraQuiet, from, to);
    moveIndexed(extraStop, from, to);
    moveIndexed(extraOutOfService, from, to);
}

void HomeDocument::renameResidentExtras(const QString &from, const QString &to)
{
    if (from == to)
        return;
    moveKey(extraResident, from, to);
    moveIndexed(extraScheduleItem, from, to);
    moveIndexed(extraAbsence, from, to);
}

std::optional<QString> documentDifference(const HomeDocument &a, const HomeDocument &b)
{
    if (const auto d = musb::homeDifference(a.home, b.home))
        return QString::fromStdString(*d);
    const auto text = [](const QJsonObject &o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); };
    const auto object = [&](const char *what, const QJsonObject &x, const QJsonObject &y) -> std::optional<QString> {
        if (x == y)
            return std::nullopt;
        return QStringLiteral("%1: %2 vs %3").arg(QLatin1String(what), text(x), text(y));
    };
    const auto hash = [&](const char *what, const QHash<QString, QJsonObject> &x,
                          const QHash<QString, QJsonObject> &y) -> std::optional<QString> {
        for (auto it = x.begin(); it != x.end(); ++it)
            if (y.value(it.key()) != it.value())
                return QStringLiteral("%1 of %2: %3 vs %4").arg(QLatin1String(what), it.key(), text(it.value()),
                                                                text(y.value(it.key())));
        for (auto it = y.begin(); it != y.end(); ++it)
            if (!x.contains(it.key()))
                return QStringLiteral("%1 of %2: {} vs %3").arg(QLatin1String(what), it.key(), text(it.value()));
        return std::nullopt;
    };
    for (const auto &d : {object("top-level members", a.extraTop, b.extraTop),
                          object("musb members", a.extraMusb, b.extraMusb),
                          object("musb.robot members", a.extraRobot, b.extraRobot),
                          object("musb.parameters members", a.extraParameters, b.extraParameters),
                          hash("feature members", a.extraFeature, b.extraFeature),
                          hash("properties members", a.extraFeatureProperties, b.extraFeatureProperties),
                          hash("geometry members", a.extraGeometry, b.extraGeometry),
                          hash("robot_quiet members", a.extraQuiet, b.extraQuiet),
                          hash("room class members", a.extraClass, b.extraClass),
                          hash("resident members", a.extraResident, b.extraResident),
                          hash("schedule item members", a.extraScheduleItem, b.extraScheduleItem),
                          hash("absence members", a.extraAbsence, b.extraAbsence),
                          hash("level members", a.extraLevel, b.extraLevel),
                          hash("stop members", a.extraStop, b.extraStop),
                          hash("out_of_service members", a.extraOutOfService, b.extraOutOfService)})
        if (d)
            return d;
    if (a.mapPath != b.mapPath)
        return QStringLiteral("map: %1 vs %2").arg(a.mapPath, b.mapPath);
    return std::nullopt;
}

} // namespace musb::doc
