#include "homelocation.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace musb::doc {

HomeLocation HomeLocation::file(const QString &path)
{
    return {Kind::File, path, {}, 0};
}

HomeLocation HomeLocation::database(const QString &db, const QString &homeName, qint64 version)
{
    return {Kind::Database, db, homeName, version};
}

QString defaultHomeFile()
{
    QStringList folders;
    if (QCoreApplication::instance())
        folders << QCoreApplication::applicationDirPath() + QStringLiteral("/../share/musb-studio/floorplans");
    folders << QStringLiteral(MUSB_INSTALL_FLOORPLANS) << QStringLiteral(MUSB_SOURCE_FLOORPLANS);
    for (const QString &folder : folders) {
        const QFileInfo file(QDir(folder).filePath(QStringLiteral("default-home.json")));
        if (file.isFile())
            return file.absoluteFilePath();
    }
    return {};
}

} // namespace musb::doc
