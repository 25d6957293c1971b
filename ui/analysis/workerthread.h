#pragma once
// How the analysis views run in the background (the experiment dialog, the simulation panel): the
// work on a thread of its own, then its result shown back on the view's thread.

#include <QObject>
#include <QThread>

#include <utility>

namespace musb::ui {

/// A thread, not yet started, that runs work. *slot holds it until it has finished; then *slot is
/// cleared, the thread deleted later and done called on owner's thread. An owner destroyed first
/// waits for the thread and deletes it itself (done is not called then).
template <class Work, class Done>
QThread *workerThread(QObject *owner, QThread **slot, Work work, Done done)
{
    QThread *thread = QThread::create(std::move(work));
    *slot = thread;
    QObject::connect(thread, &QThread::finished, owner, [slot, thread, done = std::move(done)] {
        *slot = nullptr;
        thread->deleteLater();
        done();
    });
    return thread;
}

} // namespace musb::ui
