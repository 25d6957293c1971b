#pragma once
// A command made of nested commands (`musb db …`, `musb schedule …`): a table of them and one way
// to run the one named.

#include "command/context.h"

#include <span>

class QTextStream;

namespace musb::command {

/// One nested command: its name, synopsis and description (for the usage) and what runs it.
struct Subcommand final
{
    const char *name;
    const char *synopsis;
    const char *description;
    int (*function)(Context &);
};

/// Runs the nested command of `musb group` that ctx's first argument names, with the other
/// arguments. --help or -h prints usage to out (exit 0); a missing or unknown name prints usage to
/// err (exit 2), an unknown one named first.
int runSubcommand(Context &ctx, const QString &group, std::span<const Subcommand> commands,
                  void (*usage)(QTextStream &));

} // namespace musb::command
