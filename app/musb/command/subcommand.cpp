#include "command/subcommand.h"

#include <QTextStream>

namespace musb::command {

int runSubcommand(Context &ctx, const QString &group, std::span<const Subcommand> commands,
                  void (*usage)(QTextStream &))
{
    QStringList arguments = ctx.arguments();
    const QString name = arguments.isEmpty() ? QString() : arguments.takeFirst();
    if (name == u"--help" || name == u"-h") {
        usage(ctx.out());
        return ExitOk;
    }
    for (const Subcommand &sub : commands)
        if (name == QLatin1String(sub.name)) {
            Context nested(CommandInfo{group + u' ' + name, QString::fromUtf8(sub.synopsis),
                                       QString::fromUtf8(sub.description)},
                           arguments, ctx.out(), ctx.err());
            return sub.function(nested);
        }
    if (!name.isEmpty())
        ctx.err() << "musb " << group << ": unknown command '" << name << "'\n\n";
    usage(ctx.err());
    return ExitUsage;
}

} // namespace musb::command
