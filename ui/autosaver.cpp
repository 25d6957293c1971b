#include "autosaver.h"

#include "editing/editordocument.h"
#include "document/homefile.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

namespace musb::ui {

Autosaver::Autosaver(doc::EditorDocument *document, QObject *parent)
    : QObject(parent)
    , m_doc(document)
{
    m_timer.setInterval(60 * 1000);
    connect(&m_timer, &QTimer::timeout, this, &Autosaver::writeNow);
    m_timer.start();
}

QString Autosaver::recoveryFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("recovery"));
}

void Autosaver::setSourcePath(const QString &path)
{
    if (path != m_source)
        discard();
    m_source = path;
}

QString Autosaver::recoveryFile() const
{
    // One file per source (and per process for untitled homes), so two windows do not collide.
    const QByteArray key = m_source.isEmpty() ? QByteArray("untitled-") + QByteArray::number(QCoreApplication::applicationPid())
                                              : m_source.toUtf8();
    const QString hash = QString::fromLatin1(QCryptographicHash::hash(key, QCryptographicHash::Sha1).toHex().left(16));
    return QDir(recoveryFolder()).filePath(hash + QStringLiteral(".json"));
}

bool Autosaver::writeNow()
{
    if (!m_doc->isModified())
        return false;
    QDir().mkpath(recoveryFolder());
    QString error;
    if (!doc::saveHomeFile(m_doc->document(), recoveryFile(), &error)) {
        qWarning("autosave failed: %s", qPrintable(error));
        return false;
    }
    QSaveFile source(recoveryFile() + QStringLiteral(".source"));
    if (source.open(QIODevice::WriteOnly)) {
        source.write(m_source.toUtf8());
        source.commit();
    }
    return true;
}

void Autosaver::discard()
{
    QFile::remove(recoveryFile());
    QFile::remove(recoveryFile() + QStringLiteral(".source"));
}

std::vector<Autosaver::Recovery> Autosaver::leftOver()
{
    std::vector<Recovery> out;
    const QDir dir(recoveryFolder());
    for (const QFileInfo &file : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Time)) {
        QFile source(file.absoluteFilePath() + QStringLiteral(".source"));
        QString original;
        if (source.open(QIODevice::ReadOnly))
            original = QString::fromUtf8(source.readAll());
        out.push_back({file.absoluteFilePath(), original, file.lastModified()});
    }
    return out;
}

void Autosaver::remove(const Recovery &recovery)
{
    QFile::remove(recovery.recoveryFile);
    QFile::remove(recovery.recoveryFile + QStringLiteral(".source"));
}

} // namespace musb::ui
