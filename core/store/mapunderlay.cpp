#include "mapunderlay.h"

#include "document/navmap.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace musb::store {

namespace {

constexpr qint64 kMaxMapBytes = 256 * 1024 * 1024;

std::optional<QByteArray> readAll(const QString &path, QString *why)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *why = file.errorString();
        return std::nullopt;
    }
    if (file.size() > kMaxMapBytes) {
        *why = QStringLiteral("larger than %1 MiB").arg(kMaxMapBytes >> 20);
        return std::nullopt;
    }
    return file.readAll();
}

/// Writes bytes to path unless a file is there: identical is fine, different is kept (a warning).
bool writeNew(const QString &path, const QByteArray &bytes, QStringList *warnings, QString *error)
{
    if (QFileInfo::exists(path)) {
        QString why;
        if (readAll(path, &why) != bytes)
            *warnings << QStringLiteral("%1 exists and differs from the database's copy: kept as it is").arg(path);
        return true;
    }
    QDir().mkpath(QFileInfo(path).absolutePath());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

QString yamlPathOf(const QString &homeFile, const QString &mapPath)
{
    return QFileInfo(homeFile).absoluteDir().absoluteFilePath(mapPath);
}

} // namespace

std::optional<MapUnderlay> readMapUnderlay(const QString &homeFile, const QString &mapPath, QStringList *warnings)
{
    const QString yamlPath = yamlPathOf(homeFile, mapPath);
    QString why;
    std::optional<QByteArray> yaml = readAll(yamlPath, &why);
    if (!yaml) {
        *warnings << QStringLiteral("the map %1 cannot be read (%2): stored without it").arg(yamlPath, why);
        return std::nullopt;
    }
    MapUnderlay map{*yaml, {}, {}};
    const doc::NavMapResult nav = doc::loadNavMap(yamlPath);
    if (!nav.map) {
        *warnings << nav.error + QStringLiteral(": the map's image is not stored");
        return map;
    }
    map.imageName = QFileInfo(yamlPath).absoluteDir().relativeFilePath(nav.map->imagePath);
    if (std::optional<QByteArray> image = readAll(nav.map->imagePath, &why))
        map.image = std::move(*image);
    else
        *warnings << QStringLiteral("the map image %1 cannot be read (%2)").arg(nav.map->imagePath, why);
    return map;
}

bool writeMapUnderlay(const QString &homeFile, const QString &mapPath, const MapUnderlay &map,
                      QStringList *warnings, QString *error)
{
    const QString yamlPath = yamlPathOf(homeFile, mapPath);
    if (!writeNew(yamlPath, map.yaml, warnings, error))
        return false;
    if (map.imageName.isEmpty() || map.image.isEmpty())
        return true;
    return writeNew(QFileInfo(yamlPath).absoluteDir().absoluteFilePath(map.imageName), map.image, warnings, error);
}

} // namespace musb::store
