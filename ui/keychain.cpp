#include "keychain.h"

#include <qt6keychain/keychain.h>

#include <QEventLoop>
#include <QTimer>

#include <utility>

namespace musb::ui {

namespace {

const QString kService = QStringLiteral("musb-studio");

QString reason(const QKeychain::Job &job)
{
    return job.errorString().isEmpty() ? QStringLiteral("error %1").arg(int(job.error())) : job.errorString();
}

} // namespace

void Keychain::read(const QString &key, QObject *context, ReadDone done)
{
    auto *job = new QKeychain::ReadPasswordJob(kService);
    job->setKey(key);
    QObject::connect(job, &QKeychain::Job::finished, context, [done = std::move(done)](QKeychain::Job *j) {
        auto *read = static_cast<QKeychain::ReadPasswordJob *>(j);
        if (j->error() == QKeychain::NoError)
            done(read->textData(), QString());
        else if (j->error() == QKeychain::EntryNotFound)
            done(QString(), QString());
        else
            done(std::nullopt, reason(*j));
    });
    job->start();
}

void Keychain::write(const QString &key, const QString &secret, QObject *context, WriteDone done)
{
    auto *job = new QKeychain::WritePasswordJob(kService);
    job->setInsecureFallback(false); // QtKeychain's fallback is a plain-text file: exactly what this avoids
    job->setKey(key);
    job->setTextData(secret);
    QObject::connect(job, &QKeychain::Job::finished, context, [done = std::move(done)](QKeychain::Job *j) {
        done(j->error() == QKeychain::NoError ? QString() : reason(*j));
    });
    job->start();
}

void Keychain::forget(const QString &key)
{
    auto *job = new QKeychain::DeletePasswordJob(kService);
    job->setKey(key);
    job->start();
}

std::optional<QString> Keychain::readNow(const QString &key, int timeoutMs)
{
    QEventLoop loop;
    std::optional<QString> value;
    QObject context;
    read(key, &context, [&](const std::optional<QString> &v, const QString &) {
        value = v;
        loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return value;
}

} // namespace musb::ui
