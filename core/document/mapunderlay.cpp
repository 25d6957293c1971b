#include "mapunderlay.h"

#include "cappedfile.h"
#include "homedocument.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>

namespace musb::doc {

namespace {

constexpr qint64 kMaxMapBytes = 256 * 1024 * 1024;
const char *const kMapFeature = "musb.map";

// Named tr so that lupdate finds the texts; lupdate files them under the namespace, musb::doc.
QString tr(const char *text)
{
    return QCoreApplication::translate("musb::doc", text);
}

std::optional<QByteArray> readAll(const QString &path, QString *why)
{
    ReadFailure failure;
    std::optional<QByteArray> bytes = readCapped(path, kMaxMapBytes, &failure);
    if (!bytes)
        *why = failure.tooLarge ? tr("larger than %1 MiB").arg(kMaxMapBytes >> 20) : failure.reason;
    return bytes;
}

/// musb.map as a path: relative to the home file's folder (SPEC §9), or to the working folder
/// when there is no home file.
QString yamlPathOf(const QString &homeFile, const QString &mapPath)
{
    // Lexically, as relativeFilePath made it: "sub/../maps" must not need a folder "sub".
    if (QFileInfo(mapPath).isAbsolute() || homeFile.isEmpty())
        return QDir::cleanPath(QFileInfo(mapPath).absoluteFilePath());
    return QDir::cleanPath(QFileInfo(homeFile).absoluteDir().absoluteFilePath(mapPath));
}

bool writeFile(const QString &path, const QByteArray &bytes, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        *error = tr("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

/// The yaml with its "image" naming imageName; every other byte as it was.
QByteArray withImage(const QByteArray &yaml, const QString &imageName)
{
    static const QRegularExpression plain(QStringLiteral("^[A-Za-z0-9._-]+$"));
    const QString value = plain.match(imageName).hasMatch() ? imageName : u'"' + imageName + u'"';
    static const QRegularExpression imageLine(QStringLiteral("^([ \\t]*image[ \\t]*:)[^\\r\\n]*"),
                                              QRegularExpression::MultilineOption);
    QString text = QString::fromUtf8(yaml);
    if (text.contains(imageLine))
        text.replace(imageLine, QStringLiteral("\\1 ") + value);
    else
        text.prepend(QStringLiteral("image: ") + value + u'\n');
    return text.toUtf8();
}

} // namespace

std::optional<MapUnderlay> readMapUnderlay(const QString &homeFile, const QString &mapPath, QString *why)
{
    const QString yamlPath = yamlPathOf(homeFile, mapPath);
    QString reason;
    std::optional<QByteArray> yaml = readAll(yamlPath, &reason);
    if (!yaml) {
        *why = tr("the map %1 cannot be read: %2").arg(yamlPath, reason);
        return std::nullopt;
    }
    const NavMapResult nav = loadNavMap(yamlPath);
    if (!nav.map) {
        *why = nav.error; // names the yaml, and the image where that is what fails
        return std::nullopt;
    }
    std::optional<QByteArray> image = readAll(nav.map->imagePath, &reason);
    if (!image) {
        *why = tr("the map image %1 cannot be read: %2").arg(nav.map->imagePath, reason);
        return std::nullopt;
    }
    return MapUnderlay{std::move(*yaml), QFileInfo(yamlPath).absoluteDir().relativeFilePath(nav.map->imagePath),
                       std::move(*image)};
}

NavMapResult loadUnderlay(const HomeDocument &document, const QString &homeFile)
{
    if (document.map)
        return loadNavMap(document.map->yaml, document.map->image,
                          tr("%1 (the copy stored with the home)").arg(document.mapPath));
    if (document.mapPath.isEmpty())
        return {};
    return loadNavMap(yamlPathOf(homeFile, document.mapPath));
}

NavMapResult loadLevelUnderlay(const HomeDocument &document, int level, const QString &homeFile)
{
    const auto &levels = document.home.levels;
    const bool known = level >= 0 && level < int(levels.size());
    const QString path = known ? QString::fromStdString(levels[size_t(level)].map) : QString();
    if (path.isEmpty())
        return level <= 0 ? loadUnderlay(document, homeFile) : NavMapResult{};
    const auto copy = document.levelMaps.constFind(QString::fromStdString(levels[size_t(level)].id));
    if (copy != document.levelMaps.cend())
        return loadNavMap(copy->yaml, copy->image, tr("%1 (the copy stored with the home)").arg(path));
    QString why;
    if (const std::optional<MapUnderlay> map = readMapUnderlay(homeFile, path, &why))
        return loadNavMap(map->yaml, map->image, path);
    NavMapResult failed;
    failed.error = why;
    return failed;
}

QStringList readLevelMaps(HomeDocument &document, const QString &homeFile)
{
    QStringList faults;
    for (const musb::Level &level : document.home.levels) {
        const QString id = QString::fromStdString(level.id);
        if (level.map.empty() || document.levelMaps.contains(id))
            continue;
        QString why;
        if (std::optional<MapUnderlay> map = readMapUnderlay(homeFile, QString::fromStdString(level.map), &why))
            document.levelMaps.insert(id, std::move(*map));
        else
            faults << tr("level %1 (%2): %3").arg(id, QString::fromStdString(level.name), why);
    }
    return faults;
}

Issues checkMap(const HomeDocument &document, const QString &homeFile)
{
    if (document.mapPath.isEmpty() && !document.map)
        return {};
    if (!document.map && homeFile.isEmpty() && !QFileInfo(document.mapPath).isAbsolute())
        return {Issue::warning(kMapFeature, tr("the map %1 is not stored with the home, and no home file places it: "
                                               "no underlay is drawn; open the map again")
                                                .arg(document.mapPath)
                                                .toStdString())};
    const NavMapResult loaded = loadUnderlay(document, homeFile);
    if (loaded.map)
        return {};
    return {Issue::warning(kMapFeature, (loaded.error + tr("; no underlay is drawn")).toStdString())};
}

std::optional<QString> writeMapBeside(const QString &homeFile, const MapUnderlay &map, QString *error,
                                      const QString &tag)
{
    const QFileInfo home(homeFile);
    const QDir dir = home.absoluteDir();
    if (!QDir().mkpath(dir.absolutePath())) {
        *error = tr("cannot create the folder %1").arg(dir.absolutePath());
        return std::nullopt;
    }
    const QString suffix = QFileInfo(map.imageName).suffix().isEmpty() ? QStringLiteral("pgm")
                                                                         : QFileInfo(map.imageName).suffix();
    // A level's id may hold any character: in the file name only those safe in every file system.
    static const QRegularExpression unsafe(QStringLiteral("[^A-Za-z0-9_-]"));
    const QString base = tag.isEmpty() ? home.completeBaseName()
                                       : home.completeBaseName() + u'.' + QString(tag).replace(unsafe, QStringLiteral("_"));
    const QString yamlName = base + QStringLiteral(".map.yaml");
    const QString imageName = base + QStringLiteral(".map.") + suffix;
    if (!writeFile(dir.filePath(imageName), map.image, error)
        || !writeFile(dir.filePath(yamlName), withImage(map.yaml, imageName), error))
        return std::nullopt;
    return yamlName;
}

bool placeMapFor(HomeDocument &document, const QString &fromFile, const QString &homeFile, QString *error)
{
    // Each level's map (SPEC §14) is a path relative to the home file as musb.map is: rebased too.
    for (musb::Level &level : document.home.levels) {
        const QString path = QString::fromStdString(level.map);
        const QString id = QString::fromStdString(level.id);
        const auto copy = document.levelMaps.constFind(id);
        if (!path.isEmpty() && copy != document.levelMaps.cend() && !copy->image.isEmpty()) {
            const std::optional<QString> written = writeMapBeside(homeFile, *copy, error, id);
            if (!written)
                return false;
            level.map = written->toStdString();
            continue;
        }
        if (path.isEmpty() || (fromFile.isEmpty() && !QFileInfo(path).isAbsolute()))
            continue;
        level.map = QFileInfo(homeFile).absoluteDir().relativeFilePath(yamlPathOf(fromFile, path)).toStdString();
    }
    if (document.map && !document.map->image.isEmpty()) {
        const std::optional<QString> written = writeMapBeside(homeFile, *document.map, error);
        if (!written)
            return false;
        document.mapPath = *written;
        return true;
    }
    if (document.mapPath.isEmpty() || (fromFile.isEmpty() && !QFileInfo(document.mapPath).isAbsolute()))
        return true;
    document.mapPath = QFileInfo(homeFile).absoluteDir().relativeFilePath(yamlPathOf(fromFile, document.mapPath));
    return true;
}

} // namespace musb::doc
