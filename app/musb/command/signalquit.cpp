#include "command/signalquit.h"

#include <QTimer>

#include <atomic>
#include <csignal>

namespace musb::command {

namespace {

std::atomic<bool> g_signalled{false};

void noteSignal(int)
{
    g_signalled = true; // all a signal handler may safely do
}

} // namespace

void onTerminationSignal(QObject *context, std::function<void()> onSignal)
{
    g_signalled = false;
    std::signal(SIGINT, noteSignal);
    std::signal(SIGTERM, noteSignal);
    auto *poll = new QTimer(context);
    QObject::connect(poll, &QTimer::timeout, context, [poll, onSignal = std::move(onSignal)] {
        if (!g_signalled.exchange(false))
            return;
        poll->stop();
        onSignal();
    });
    poll->start(100);
}

} // namespace musb::command
