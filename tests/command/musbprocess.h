#pragma once
// Runs the real `musb` binary for the command tests, and builds broken home files from the default one.

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

namespace musbtest {

/// One finished run of `musb`.
struct Run
{
    int exitCode = -1;
    QByteArray out;
    QByteArray err;

    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
    bool isJson() const
    {
        QJsonParseError e;
        QJsonDocument::fromJson(out, &e);
        return e.error == QJsonParseError::NoError;
    }
};

inline QString musbBinary() { return QStringLiteral(MUSB_BINARY_DIR "/app/musb/musb"); }
inline QString defaultHome() { return QStringLiteral(MUSB_FLOORPLANS "/default-home.json"); }

inline Run runMusb(const QStringList &arguments, int timeoutMs = 240000)
{
    QProcess process;
    process.start(musbBinary(), arguments);
    Run run;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        return run;
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

/// The default home's JSON, to read ids from and to break.
inline QJsonObject defaultHomeJson()
{
    QFile file(defaultHome());
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

/// Writes bytes to name inside dir and returns the path.
inline QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = dir.filePath(name);
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(bytes);
    return path;
}

inline QString writeHome(const QTemporaryDir &dir, const QString &name, const QJsonObject &home)
{
    return writeFile(dir, name, QJsonDocument(home).toJson());
}

} // namespace musbtest
