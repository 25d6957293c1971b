#pragma once
// What every `musb` subcommand shares (SPEC §10): the output streams, option parsing with the exit
// codes, loading a home from a file or a database, times, dates, detections, lists, and JSON.

#include "document/homedocument.h"
#include "document/qtstring.h"
#include "store/homeloader.h"
#include "model/home.h"
#include "model/issue.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QList>
#include <QString>
#include <QStringList>
#include <QTextStream>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace musb {
class LearnedBehaviour;
}

namespace musb {
struct ResidentBehaviour;
}

namespace musb::command {

/// A number for JSON output: null where it is not finite (a mean over nobody).
inline QJsonValue jsonNumber(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

/// A seed in JSON: a number while a double holds it exactly (up to 2^53), else its digits as a
/// string, so that no reader rounds it.
QJsonValue seedJson(std::uint64_t seed);

/// The exit codes of SPEC §10.
enum ExitCode : int {
    ExitOk = 0,    ///< success, warnings alone included
    ExitInput = 1, ///< input that does not hold: a fault in a file or db, an unknown id, …
    ExitUsage = 2, ///< an unknown option, a missing argument, a time or number that does not parse
};

/// Leaves a subcommand with an exit code; run() prints the messages on stderr, one a line.
class CommandExit final
{
public:
    CommandExit(int code, QStringList messages = {}) : m_code(code), m_messages(std::move(messages)) {}
    static CommandExit usage(const QString &message) { return {ExitUsage, {message}}; }
    static CommandExit input(const QString &message) { return {ExitInput, {message}}; }
    static CommandExit input(QStringList messages) { return {ExitInput, std::move(messages)}; }
    int code() const { return m_code; }
    const QStringList &messages() const { return m_messages; }

private:
    int m_code;
    QStringList m_messages;
};

/// A home read from a file or a database, with what a database adds for the query's date
/// (store::HomeLoader, which the studio uses too).
using LoadedHome = store::LoadedHome;
/// What reading a home gives before it is trusted: the home if it parsed, and every fault.
using HomeSource = store::HomeRead;

/// One subcommand's name and help, as the dispatch table in command.cpp lists it.
struct CommandInfo final
{
    QString name;
    QString synopsis;    ///< e.g. "HOME --find IDS --at TIME --deadline TIME [options]"
    QString description; ///< one sentence
};

/// The shared state and helpers of one subcommand run; subcommands declare options, call parse(),
/// then read typed values, each of which ends the run with exit 2 (or 1) when it does not hold.
class Context final
{
public:
    Context(CommandInfo info, QStringList arguments, QTextStream &out, QTextStream &err);

    const CommandInfo &info() const { return m_info; }
    QTextStream &out() { return m_out; }
    QTextStream &err() { return m_err; }

    // Declaring options; parse() adds --help.
    void addOption(const QCommandLineOption &option);
    void addValueOption(const QString &name, const QString &valueName, const QString &description,
                        const QString &defaultValue = {});
    void addFlag(const QString &name, const QString &description);
    /// HOME (positional) or --db DB --home NAME.
    void addHomeOptions();
    /// A further positional argument (after HOME); repeatable: any number of them (≥ 0).
    void addPositional(const QString &name, const QString &description, bool repeatable = false);
    void addJsonOption();
    void addDateOption();
    /// --world paper|habits, --world-seed S, --habit-strength P (SPEC §15).
    void addWorldOptions();
    void addSeenOption();
    /// --find, --at, --deadline, --from, --seen: the query options of plan, simulate, dispatch.
    void addQueryOptions();
    /// Parses the arguments: a usage error, or --help (exit 0), ends the run.
    void parse();

    bool isSet(const QString &name) const { return m_parser.isSet(name); }
    QString value(const QString &name) const { return m_parser.value(name); }
    /// The option's value; a usage error when it is missing.
    QString required(const QString &name) const;
    bool json() const { return m_parser.isSet(QStringLiteral("json")); }
    /// The positional arguments after HOME (those of addPositional()).
    QStringList positional() const;
    /// The raw arguments after the subcommand's name (e.g. for nested subcommands).
    const QStringList &arguments() const { return m_arguments; }

    // Typed values (exit 2 when they do not parse, exit 1 when they do not hold).
    Date date() const;                                 ///< --date, default today (local time)
    Seconds time(const QString &name) const;           ///< HH:MM[:SS], required
    Seconds deadline(const QString &name, Seconds start) const; ///< also +MINUTES; after start
    QStringList list(const QString &name) const;       ///< "a,b,c"
    std::vector<int> intList(const QString &name, const std::vector<int> &fallback) const;
    double number(const QString &name, double fallback) const;
    int integer(const QString &name, int fallback, int minimum) const;
    /// A random seed, 0 … 2^64 − 1 (the experiment's run seeds use the whole range).
    std::uint64_t seed(const QString &name, std::uint64_t fallback) const;
    /// The simulated world of the --world options into residents' behaviour (exit 2 if unknown).
    void applyWorld(ResidentBehaviour &residents) const;
    bool onOff(const QString &name, bool fallback) const; ///< on|off
    /// --seen RESIDENT@REGION@TIME…, checked against home.
    std::vector<Detection> seen(const Home &home) const;
    /// --find (required): known residents, none twice, none absent on date.
    std::vector<std::string> residents(const Home &home, const Date &date,
                                       const QString &name = QStringLiteral("find")) const;
    /// The query of addQueryOptions() for date over loaded (its detections, then --seen).
    Query query(const LoadedHome &loaded, const Date &date, bool withFind = true) const;
    /// Usage checks of the query options (exit 2) that need no home: call before loadHome().
    void checkQueryUsage(bool findRequired = true) const;
    /// A region id argument (e.g. --from); fallback when not given.
    std::string region(const Home &home, const QString &name, const std::string &fallback) const;

    // Homes.
    /// HOME, or DB for --db: the prefix of the home's messages.
    QString homeName() const;
    /// The home of HOME or --db/--home with every fault, without failing.
    HomeSource readHome(const Date &date) const;
    /// The home, validated: faults end the run (exit 1, one line each), warnings are printed.
    LoadedHome loadHome(const Date &date);

    // Output.
    /// Before any work: each of these options that is set names a file that can be written (its
    /// folder exists and takes files; it is no folder itself; "-" is stdout). Exit 1 naming
    /// every one that cannot, so that a long run never ends in nothing written.
    void checkOutputs(std::initializer_list<const char *> options) const;
    void writeJson(const QJsonObject &object);
    void printWarning(const QString &source, const Issue &issue);

private:
    QString optionList() const;
    void checkPositionals() const;
    QStringList issueLines(const QString &source, const Issues &issues) const;

    CommandInfo m_info;
    QStringList m_arguments;
    QTextStream &m_out;
    QTextStream &m_err;
    QCommandLineParser m_parser;
    QList<QCommandLineOption> m_options;
    bool m_homeOptions = false;
    int m_positionals = 0;
    bool m_repeatable = false;
    QStringList m_positionalHelp;
};

// Small conversions every subcommand needs.
QString timeString(Seconds t); ///< "HH:MM:SS"
QString issueText(const Issue &issue); ///< "FEATURE: message" (or the message alone)
QJsonArray issuesJson(const Issues &issues, bool errors);

} // namespace musb::command
