#include "command/context.h"

#include "simulation/residentagent.h"

#include "document/homefile.h"
#include "document/qtstring.h"
#include "store/location.h"
#include "store/storeerror.h"
#include "model/date.h"
#include "model/validation.h"

#include <QDate>
#include <QFileInfo>
#include <QJsonDocument>
#include <QRegularExpression>

#include <cmath>
#include <set>

namespace musb::command {

namespace {

const QString kDb = QStringLiteral("db");
const QString kHomeName = QStringLiteral("home");

QString quoted(const QString &text) { return QLatin1Char('\'') + text + QLatin1Char('\''); }

} // namespace

QString timeString(Seconds t) { return qs(formatTimeOfDay(t)); }

QString issueText(const Issue &issue)
{
    return issue.feature.empty() ? qs(issue.message) : qs(issue.feature + ": " + issue.message);
}

QJsonArray issuesJson(const Issues &issues, bool errors)
{
    QJsonArray array;
    for (const Issue &issue : issues)
        if (issue.isError() == errors)
            array.append(QJsonObject{{QStringLiteral("feature"), qs(issue.feature)},
                                     {QStringLiteral("message"), qs(issue.message)}});
    return array;
}

Context::Context(CommandInfo info, QStringList arguments, QTextStream &out, QTextStream &err)
    : m_info(std::move(info))
    , m_arguments(std::move(arguments))
    , m_out(out)
    , m_err(err)
{
    m_parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
    m_parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
}

void Context::addOption(const QCommandLineOption &option)
{
    m_parser.addOption(option);
    m_options.append(option);
}

void Context::addValueOption(const QString &name, const QString &valueName,
                             const QString &description, const QString &defaultValue)
{
    QCommandLineOption option(name, description, valueName);
    if (!defaultValue.isEmpty())
        option.setDefaultValue(defaultValue);
    addOption(option);
}

void Context::addFlag(const QString &name, const QString &description)
{
    addOption(QCommandLineOption(name, description));
}

void Context::addHomeOptions()
{
    m_homeOptions = true;
    addValueOption(kDb, QStringLiteral("DB"),
                   QStringLiteral("read the home from a database (a file or a postgresql:// URL)"));
    addValueOption(kHomeName, QStringLiteral("NAME"), QStringLiteral("the home's name in --db"));
}

void Context::addPositional(const QString &name, const QString &description, bool repeatable)
{
    ++m_positionals;
    m_repeatable = m_repeatable || repeatable;
    m_positionalHelp << QStringLiteral("  ") + name.leftJustified(30) + QLatin1Char(' ') + description;
}

QStringList Context::positional() const
{
    return m_parser.positionalArguments().mid(m_homeOptions && !isSet(kDb) ? 1 : 0);
}

void Context::addQueryOptions()
{
    addValueOption(QStringLiteral("find"), QStringLiteral("IDS"), QStringLiteral("residents to find, in this order: r03,r07"));
    addValueOption(QStringLiteral("at"), QStringLiteral("TIME"), QStringLiteral("start of the search, HH:MM[:SS]"));
    addValueOption(QStringLiteral("deadline"), QStringLiteral("TIME"), QStringLiteral("HH:MM[:SS], or +MINUTES after --at"));
    addValueOption(QStringLiteral("from"), QStringLiteral("REGION"), QStringLiteral("the robot's region (default robot.start_region)"));
    addSeenOption();
}

void Context::checkQueryUsage(bool findRequired) const
{
    deadline(QStringLiteral("deadline"), time(QStringLiteral("at")));
    if (findRequired)
        required(QStringLiteral("find"));
    for (const QString &text : m_parser.values(QStringLiteral("seen")))
        if (text.split(u'@').size() != 3 || !parseTimeOfDay(text.section(u'@', 2).toStdString()))
            throw CommandExit::usage(QStringLiteral("--seen ") + quoted(text)
                                     + QStringLiteral(" is not RESIDENT@REGION@HH:MM[:SS]"));
}

Query Context::query(const LoadedHome &loaded, const Date &date, bool withFind) const
{
    const Home &home = loaded.home();
    Query q;
    q.start = time(QStringLiteral("at"));
    q.deadline = deadline(QStringLiteral("deadline"), q.start);
    if (withFind)
        q.find = residents(home, date);
    q.from = region(home, QStringLiteral("from"), home.robotStartRegion);
    q.date = date;
    q.seen = loaded.detections;
    for (Detection &d : seen(home))
        q.seen.push_back(std::move(d));
    return q;
}

void Context::addJsonOption()
{
    addFlag(QStringLiteral("json"), QStringLiteral("machine-readable output on stdout"));
}

void Context::addDateOption()
{
    addValueOption(QStringLiteral("date"), QStringLiteral("YYYY-MM-DD"),
                   QStringLiteral("the day whose schedule items apply (default today)"));
}

void Context::addWorldOptions()
{
    addValueOption(QStringLiteral("world"), QStringLiteral("paper|habits"),
                   QStringLiteral("the simulated residents: the paper's (§7), or with habits a schedule does not say"),
                   QStringLiteral("paper"));
    addValueOption(QStringLiteral("world-seed"), QStringLiteral("S"), QStringLiteral("with --world habits: whose habits"),
                   QStringLiteral("1"));
    addValueOption(QStringLiteral("habit-strength"), QStringLiteral("P"),
                   QStringLiteral("with --world habits: how often a habit wins a spare-time choice in its window"),
                   QStringLiteral("0.7"));
}

void Context::applyWorld(ResidentBehaviour &residents) const
{
    const QString world = value(QStringLiteral("world"));
    if (world != u"paper" && world != u"habits")
        throw CommandExit::usage(QStringLiteral("--world must be paper or habits, not '%1'").arg(world));
    residents.habits = world == u"habits";
    residents.habitSeed = seed(QStringLiteral("world-seed"), 1);
    residents.habitStrength = number(QStringLiteral("habit-strength"), 0.7);
    if (!(residents.habitStrength >= 0 && residents.habitStrength <= 1))
        throw CommandExit::usage(QStringLiteral("--habit-strength must be a probability in [0, 1]"));
}

void Context::addSeenOption()
{
    addValueOption(QStringLiteral("seen"), QStringLiteral("RESIDENT@REGION@TIME"),
                   QStringLiteral("a detection of the day (repeatable)"));
}

QString Context::optionList() const
{
    QStringList lines;
    for (const QCommandLineOption &option : m_options) {
        QString head = QStringLiteral("--") + option.names().constFirst();
        if (!option.valueName().isEmpty())
            head += QLatin1Char(' ') + option.valueName();
        QString line = QStringLiteral("  ") + head.leftJustified(30) + QLatin1Char(' ')
                       + option.description();
        if (!option.defaultValues().isEmpty())
            line += QStringLiteral(" (default ") + option.defaultValues().join(u',') + u')';
        lines << line;
    }
    lines << QStringLiteral("  ") + QStringLiteral("--help").leftJustified(30)
                 + QStringLiteral(" this help");
    return lines.join(u'\n');
}

void Context::parse()
{
    const QCommandLineOption help(QStringList{QStringLiteral("help"), QStringLiteral("h")});
    m_parser.addOption(help);
    if (!m_parser.parse(QStringList{QStringLiteral("musb")} + m_arguments))
        throw CommandExit::usage(m_parser.errorText());
    if (m_parser.isSet(help)) {
        m_out << "Usage: musb " << m_info.name << ' ' << m_info.synopsis << "\n\n"
              << m_info.description << '\n';
        if (!m_positionalHelp.isEmpty())
            m_out << "\nArguments:\n" << m_positionalHelp.join(u'\n') << '\n';
        m_out << "\nOptions:\n" << optionList() << '\n';
        throw CommandExit(ExitOk);
    }
    checkPositionals();
}

void Context::checkPositionals() const
{
    const QStringList all = m_parser.positionalArguments();
    const bool db = m_homeOptions && (isSet(kDb) || isSet(kHomeName));
    if (db && (!isSet(kDb) || !isSet(kHomeName)))
        throw CommandExit::usage(QStringLiteral("--db and --home go together"));
    if (m_homeOptions && !db && all.isEmpty())
        throw CommandExit::usage(QStringLiteral("missing HOME (a home file) or --db DB --home NAME"));
    const bool file = m_homeOptions && !db;
    const qsizetype given = all.size() - (file ? 1 : 0);
    if (given > m_positionals && !m_repeatable)
        throw CommandExit::usage(db && given == 1 && m_positionals == 0
                                     ? QStringLiteral("give either HOME or --db DB --home NAME, not both")
                                     : QStringLiteral("unexpected argument ") + quoted(all.constLast()));
    if (given < m_positionals - (m_repeatable ? 1 : 0))
        throw CommandExit::usage(QStringLiteral("missing argument ") + m_positionalHelp.value(given).trimmed().section(u' ', 0, 0));
}

QString Context::required(const QString &name) const
{
    const QString text = m_parser.value(name); // the default value when not set
    if (!m_parser.isSet(name) && text.isEmpty())
        throw CommandExit::usage(QStringLiteral("missing --") + name);
    return text;
}

Date Context::date() const
{
    if (!isSet(QStringLiteral("date"))) {
        const QDate today = QDate::currentDate();
        return Date{today.year(), today.month(), today.day()};
    }
    const QString text = value(QStringLiteral("date"));
    const auto parsed = Date::parse(text.toStdString());
    if (!parsed)
        throw CommandExit::usage(QStringLiteral("--date ") + quoted(text) + QStringLiteral(" is not a date YYYY-MM-DD"));
    return *parsed;
}

Seconds Context::time(const QString &name) const
{
    const QString text = required(name);
    const auto parsed = parseTimeOfDay(text.toStdString());
    if (!parsed)
        throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(text)
                                 + QStringLiteral(" is not a time HH:MM[:SS] (00:00 to 24:00)"));
    return *parsed;
}

Seconds Context::deadline(const QString &name, Seconds start) const
{
    const QString text = required(name);
    Seconds deadline = 0;
    if (text.startsWith(u'+')) {
        bool ok = false;
        const double minutes = text.mid(1).toDouble(&ok);
        if (!ok || !std::isfinite(minutes))
            throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(text)
                                     + QStringLiteral(" is not +MINUTES"));
        deadline = start + minutes * 60;
    } else {
        const auto parsed = parseTimeOfDay(text.toStdString());
        // A well-formed time past midnight (24:30) is the same mistake as +MINUTES past it:
        // a deadline after 24:00 (exit 1 below), not a time that does not parse.
        static const QRegularExpression pastMidnight(QStringLiteral("^(2[4-9]|[3-9][0-9]):([0-5][0-9])(?::([0-5][0-9]))?$"));
        const QRegularExpressionMatch late = pastMidnight.match(text);
        if (parsed)
            deadline = *parsed;
        else if (late.hasMatch())
            deadline = late.captured(1).toInt() * 3600.0 + late.captured(2).toInt() * 60.0 + late.captured(3).toInt();
        else
            throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(text)
                                     + QStringLiteral(" is not a time HH:MM[:SS] or +MINUTES"));
    }
    if (deadline <= start)
        throw CommandExit::input(QStringLiteral("--") + name + QStringLiteral(": the deadline ")
                                 + timeString(deadline) + QStringLiteral(" is not after the start ")
                                 + timeString(start));
    if (deadline > kDaySeconds)
        throw CommandExit::input(QStringLiteral("--") + name + QStringLiteral(": the deadline is after 24:00 (")
                                 + QString::number((deadline - kDaySeconds) / 60)
                                 + QStringLiteral(" min past midnight); plans cover one day"));
    return deadline;
}

QStringList Context::list(const QString &name) const
{
    QStringList items;
    for (const QString &value : m_parser.values(name))
        for (const QString &item : value.split(u','))
            if (!item.trimmed().isEmpty())
                items << item.trimmed();
    return items;
}

std::vector<int> Context::intList(const QString &name, const std::vector<int> &fallback) const
{
    if (!isSet(name))
        return fallback;
    std::vector<int> numbers;
    for (const QString &item : list(name)) {
        bool ok = false;
        const int n = item.toInt(&ok);
        if (!ok || n <= 0)
            throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(item)
                                     + QStringLiteral(" is not a positive whole number"));
        numbers.push_back(n);
    }
    if (numbers.empty())
        throw CommandExit::usage(QStringLiteral("--") + name + QStringLiteral(" is empty"));
    return numbers;
}

double Context::number(const QString &name, double fallback) const
{
    if (!isSet(name))
        return fallback;
    bool ok = false;
    const double n = value(name).toDouble(&ok);
    if (!ok || !std::isfinite(n))
        throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(value(name))
                                 + QStringLiteral(" is not a number"));
    return n;
}

int Context::integer(const QString &name, int fallback, int minimum) const
{
    if (!isSet(name))
        return fallback;
    bool ok = false;
    const int n = value(name).toInt(&ok);
    if (!ok || n < minimum)
        throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(value(name))
                                 + QStringLiteral(" is not a whole number ≥ ") + QString::number(minimum));
    return n;
}

QJsonValue seedJson(std::uint64_t seed)
{
    if (seed <= (std::uint64_t(1) << 53))
        return QJsonValue(static_cast<qint64>(seed));
    return QJsonValue(QString::number(static_cast<qulonglong>(seed)));
}

std::uint64_t Context::seed(const QString &name, std::uint64_t fallback) const
{
    if (!isSet(name))
        return fallback;
    bool ok = false;
    const QString text = value(name).trimmed();
    const qulonglong n = text.startsWith(u'-') || text.startsWith(u'+') ? 0 : text.toULongLong(&ok, 10);
    if (!ok)
        throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(value(name))
                                 + QStringLiteral(" is not a whole number from 0 to 18446744073709551615"));
    return n;
}

bool Context::onOff(const QString &name, bool fallback) const
{
    if (!isSet(name))
        return fallback;
    const QString text = value(name).toLower();
    if (text == u"on")
        return true;
    if (text == u"off")
        return false;
    throw CommandExit::usage(QStringLiteral("--") + name + u' ' + quoted(value(name))
                             + QStringLiteral(" is not on or off"));
}

std::vector<Detection> Context::seen(const Home &home) const
{
    std::vector<Detection> detections;
    QStringList faults;
    for (const QString &text : m_parser.values(QStringLiteral("seen"))) {
        const QStringList parts = text.split(u'@');
        const auto t = parts.size() == 3 ? parseTimeOfDay(parts[2].toStdString()) : std::nullopt;
        if (!t)
            throw CommandExit::usage(QStringLiteral("--seen ") + quoted(text)
                                     + QStringLiteral(" is not RESIDENT@REGION@HH:MM[:SS]"));
        const std::string resident = parts[0].toStdString();
        const std::string region = parts[1].toStdString();
        if (!home.findResident(resident))
            faults << QStringLiteral("--seen: unknown resident ") + quoted(parts[0]);
        if (!home.findRegion(region))
            faults << QStringLiteral("--seen: unknown region ") + quoted(parts[1]);
        detections.push_back(Detection{resident, region, *t});
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
    return detections;
}

std::vector<std::string> Context::residents(const Home &home, const Date &date, const QString &name) const
{
    const QStringList ids = list(name);
    if (ids.isEmpty())
        throw CommandExit::usage(QStringLiteral("missing --") + name + QStringLiteral(" (residents a,b,c)"));
    QStringList faults;
    std::set<std::string> named;
    std::vector<std::string> found;
    for (const QString &id : ids) {
        const std::string key = id.toStdString();
        const Resident *resident = home.findResident(key);
        if (!resident)
            faults << QStringLiteral("--") + name + QStringLiteral(": unknown resident ") + quoted(id);
        else if (resident->isAbsentOn(date))
            faults << QStringLiteral("--") + name + QStringLiteral(": resident ") + quoted(id)
                          + QStringLiteral(" is absent on ") + qs(date.toString())
                          + QStringLiteral(" and cannot be searched for");
        else if (!named.insert(key).second)
            faults << QStringLiteral("--") + name + QStringLiteral(": resident ") + quoted(id)
                          + QStringLiteral(" is named twice");
        found.push_back(key);
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
    return found;
}

std::string Context::region(const Home &home, const QString &name, const std::string &fallback) const
{
    if (!isSet(name))
        return fallback;
    const std::string id = value(name).toStdString();
    if (!home.findRegion(id))
        throw CommandExit::input(QStringLiteral("--") + name + QStringLiteral(": unknown region ")
                                 + quoted(value(name)));
    return id;
}

HomeSource Context::readHome(const Date &date) const
{
    if (!isSet(kDb))
        return store::HomeLoader::readFile(m_parser.positionalArguments().value(0));
    store::OpenOptions options;
    options.readOnly = true; // planning reads: no scan of the whole file, no purge
    return store::HomeLoader::readDatabase(value(kDb), value(kHomeName), date, options);
}

QStringList Context::issueLines(const QString &source, const Issues &issues) const
{
    QStringList lines;
    for (const Issue &issue : issues)
        if (issue.isError())
            lines << source + QStringLiteral(": ") + issueText(issue);
    return lines;
}

QString Context::homeName() const
{
    if (!isSet(kDb))
        return m_parser.positionalArguments().value(0);
    // Messages name the database without its password (SPEC §8); the home's name follows.
    QString db = value(kDb);
    try {
        db = store::Location::parse(db).display();
    } catch (const store::StoreError &) {
        db = QStringLiteral("the database");
    }
    return isSet(kHomeName) ? db + QStringLiteral(" home '") + value(kHomeName) + u'\'' : db;
}

LoadedHome Context::loadHome(const Date &date)
{
    HomeSource source = readHome(date);
    const QString name = homeName();
    if (!source.home || hasErrors(source.issues)) {
        QStringList lines = issueLines(name, source.issues);
        if (lines.isEmpty())
            lines << name + QStringLiteral(": the home could not be read");
        throw CommandExit::input(lines);
    }
    for (const Issue &issue : source.issues)
        if (!issue.isError()) {
            printWarning(name, issue);
            source.home->warnings.push_back(issue);
        }
    return std::move(*source.home);
}

void Context::checkOutputs(std::initializer_list<const char *> options) const
{
    QStringList faults;
    for (const char *option : options) {
        const QString name = QString::fromLatin1(option);
        if (!isSet(name) || value(name) == u"-")
            continue;
        const QString path = value(name);
        const QFileInfo file(path);
        const QFileInfo folder(file.absolutePath());
        if (file.isDir())
            faults << QStringLiteral("--%1 %2: it is a folder, not a file").arg(name, path);
        else if (!folder.isDir())
            faults << QStringLiteral("--%1 %2: the folder %3 does not exist").arg(name, path, folder.filePath());
        else if (!folder.isWritable() || (file.exists() && !file.isWritable()))
            faults << QStringLiteral("--%1 %2: cannot write there").arg(name, path);
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
}

void Context::writeJson(const QJsonObject &object)
{
    m_out << QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Indented));
}

void Context::printWarning(const QString &source, const Issue &issue)
{
    m_err << "warning: ";
    if (!source.isEmpty())
        m_err << source << ": ";
    m_err << issueText(issue) << '\n';
}

} // namespace musb::command
