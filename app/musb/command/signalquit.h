#pragma once
// Ctrl-C and SIGTERM for the long-running subcommands (robot-sim, dispatch --follow): the signal
// only sets a flag; a timer in the event loop sees it and calls the handler.

#include <functional>

class QObject;

namespace musb::command {

/// Installs SIGINT and SIGTERM handlers; onSignal runs in the event loop of context's thread.
void onTerminationSignal(QObject *context, std::function<void()> onSignal);

} // namespace musb::command
