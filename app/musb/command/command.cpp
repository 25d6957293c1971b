#include "command/command.h"

#include "command/context.h"
#include "model/error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QLocale>
#include <QTextStream>

#include <exception>

#include <cerrno>
#include <sys/stat.h>
#include <unistd.h>

// The subcommands, in the order `musb --help` lists them: X(function, name, synopsis, description).
//
// To add one, e.g. `simulate`:
//   1. write app/musb/command/simulatecommand.cpp defining, in namespace musb::command,
//          int simulateCommand(Context &ctx)
//      that declares its options (ctx.addHomeOptions(), ctx.addValueOption(…), …), calls
//      ctx.parse(), reads typed values (ctx.time(), ctx.residents(), …; each ends the run with
//      exit 2 or 1 by itself) and returns ExitOk — plancommand.cpp is the pattern;
//   2. add ONE line below. The library globs *.cpp: no CMake edit.
// A nested command (`db init|import|…`) registers one entry and dispatches on ctx.arguments().
#define MUSB_SUBCOMMANDS(X)                                                                        \
    X(validateCommand, "validate", "HOME [--json]",                                                \
      "Check a home: every fault and warning, one a line; exit 1 if any fault.")                   \
    X(planCommand, "plan", "HOME --find IDS --at TIME --deadline TIME|+MIN [options]",             \
      "Plan the robot's search for residents, in this order, before the deadline.")                \
    X(inspectCommand, "inspect", "HOME --component NAME --at TIME (--resident ID | --find IDS …)", \
      "Show one resident's likelihoods at one time, or a query's priorities.")                     \
    X(benchCommand, "bench", "HOME [--k 1,5,10,15] [--horizon 10,30,60,120] [--repeat N]",         \
      "Time the pre-computation and the plans (the paper's Fig. 6).")                            \
    X(simulateCommand, "simulate", "HOME --strategy NAME --find IDS --at TIME --deadline TIME [--seed S] [--png F]", "Simulate one search run: its trace and metrics.") \
    X(experimentCommand, "experiment", "HOME [--runs 20] [--n 5,10,15] [--deadlines …] [--csv F] [--png F]", "Compare M-USB with the walks (the paper's Table 2, Fig. 5).") \
    X(dbCommand, "db", "init|import|export|list|forget [--db DB] …", "The care home's database (musb db --help).") \
    X(detectCommand, "detect", "[--db DB] --home NAME RESIDENT@REGION@TIME… [--source robot|staff] [--date D] [--list]", "Record detections, the robot's or staff's; list the day's.") \
    X(robotSimCommand, "robot-sim", "HOME [--listen 127.0.0.1:9090] [--speedup N] [--seed S] [--token T] [--cert F --key F]", "A simulated robot speaking rosbridge v2 (SPEC §11).") \
    X(dispatchCommand, "dispatch", "HOME --robot ws://HOST:PORT --find IDS --at TIME --deadline TIME [--follow] [--token T] [--ca F] [--nav2 L]", "Send a plan to the robot and follow it, replanning on detections.") \
    X(learnCommand, "learn", "[--db DB] --home NAME --date D", "Learn a day's detections into L_l (Eq. 5–6), once.") \
    X(scheduleCommand, "schedule", "import|export|template …", "Schedules from the home's calendars (.ics, .csv) and back (musb schedule --help).")

namespace musb::command {

#define MUSB_DECLARE_SUBCOMMAND(function, name, synopsis, description) int function(Context &);
MUSB_SUBCOMMANDS(MUSB_DECLARE_SUBCOMMAND)
#undef MUSB_DECLARE_SUBCOMMAND

namespace {

/// One row of the dispatch table.
struct Subcommand final
{
    int (*function)(Context &);
    CommandInfo info;
};

const std::vector<Subcommand> &subcommands()
{
#define MUSB_SUBCOMMAND_ENTRY(function, name, synopsis, description)                               \
    Subcommand{&function, CommandInfo{QStringLiteral(name), QStringLiteral(synopsis),                \
                                      QStringLiteral(description)}},
    static const std::vector<Subcommand> table{MUSB_SUBCOMMANDS(MUSB_SUBCOMMAND_ENTRY)};
#undef MUSB_SUBCOMMAND_ENTRY
    return table;
}

const Subcommand *find(const QString &name)
{
    for (const Subcommand &s : subcommands())
        if (s.info.name == name)
            return &s;
    return nullptr;
}

QString commandList()
{
    QString text = QStringLiteral("Commands:\n");
    for (const Subcommand &s : subcommands())
        text += QStringLiteral("  ") + s.info.name.leftJustified(10) + u' ' + s.info.description + u'\n';
    return text;
}

void printUsage(QTextStream &stream)
{
    stream << "Usage: musb COMMAND [options]\n"
              "Plans a care robot's search for several residents (the M-USB Search).\n\n"
           << commandList()
           << "\nRun 'musb help COMMAND' for a command's options; 'musb --version' for the version.\n"
              "Exit status: 0 success (warnings included), 1 input that does not hold, 2 usage.\n";
}

int runSubcommand(const Subcommand &sub, const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    Context ctx(sub.info, arguments, out, err);
    try {
        return sub.function(ctx);
    } catch (const CommandExit &exit) {
        const QString prefix = QStringLiteral("musb ") + sub.info.name + QStringLiteral(": ");
        for (const QString &message : exit.messages())
            err << (exit.code() == ExitUsage ? prefix : QString()) << message << '\n';
        if (exit.code() == ExitUsage)
            err << "Try 'musb help " << sub.info.name << "'.\n";
        return exit.code();
    } catch (const musb::InputError &error) {
        for (const Issue &issue : error.issues())
            err << issueText(issue) << '\n';
        return ExitInput;
    } catch (const std::exception &error) {
        err << "musb " << sub.info.name << ": " << error.what() << '\n';
        return ExitInput;
    }
}

int dispatch(QStringList arguments, QTextStream &out, QTextStream &err)
{
    if (arguments.isEmpty()) {
        printUsage(err);
        return ExitUsage;
    }
    const QString first = arguments.takeFirst();
    if (first == u"--help" || first == u"-h" || (first == u"help" && arguments.isEmpty())) {
        printUsage(out);
        return ExitOk;
    }
    if (first == u"--version") {
        out << "musb " << QCoreApplication::applicationVersion() << '\n';
        return ExitOk;
    }
    const QString name = first == u"help" ? arguments.value(0) : first;
    const Subcommand *sub = find(name);
    if (!sub) {
        err << "musb: unknown " << (name.startsWith(u'-') ? "option" : "command") << " '" << name
            << "'\n\n" << commandList();
        return ExitUsage;
    }
    // "musb help db import" is the help of "db import": what follows the command, then --help.
    return runSubcommand(*sub, first == u"help" ? arguments.mid(1) << QStringLiteral("--help") : arguments,
                         out, err);
}

// Without a login session (cron, ssh, CI) XDG_RUNTIME_DIR is unset and Qt warns on every run
// before falling back to <tmp>/runtime-<uid>; make that fallback ourselves, quietly, so that
// stderr holds only what the command has to say. Qt still checks the folder's owner and mode.
void ensureRuntimeDir()
{
    if (!qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR"))
        return;
    const QByteArray dir = QFile::encodeName(QDir::tempPath()) + "/runtime-" + QByteArray::number(getuid());
    if (::mkdir(dir.constData(), 0700) == 0 || errno == EEXIST)
        qputenv("XDG_RUNTIME_DIR", dir);
}

} // namespace

int run(int argc, char *argv[])
{
    // Headless: images are painted offscreen; a QGuiApplication is needed for fonts.
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    ensureRuntimeDir();
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("musb"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MUSB_VERSION));
    // What musb writes (text, JSON, the images' numbers) is the same on every system: "0.5",
    // never the system's "0,5". The studio draws the same images in its own language's numbers.
    QLocale::setDefault(QLocale::c());
    QTextStream out(stdout);
    QTextStream err(stderr);
    return dispatch(QCoreApplication::arguments().mid(1), out, err);
}

} // namespace musb::command
