// `musb schedule import|export|template` (issue 16): schedules from the home's calendars
// (iCalendar, CSV) and back, through core/calendar's one import workflow.

#include "command/context.h"
#include "command/storeaccess.h"
#include "command/subcommand.h"

#include "calendar/calendarmapping.h"
#include "calendar/csvschedule.h"
#include "calendar/icalendarreader.h"
#include "calendar/icalendarwriter.h"
#include "calendar/scheduleimport.h"
#include "document/homefile.h"
#include "store/store.h"

#include <QFile>
#include <QSaveFile>

namespace musb::command {

namespace {

using calendar::ImportPreview;
using calendar::ItemChange;

const QString kScheduleDays = QStringLiteral("days");
const QString kScheduleMapping = QStringLiteral("mapping");
const QString kScheduleOutput = QStringLiteral("output");

QJsonObject scheduleChangeJson(const ItemChange &c)
{
    return {{QStringLiteral("resident"), c.resident}, {QStringLiteral("title"), c.title},
            {QStringLiteral("when"), c.when},         {QStringLiteral("detail"), c.detail},
            {QStringLiteral("uid"), c.uid},           {QStringLiteral("file"), c.file}};
}

QJsonObject importPreviewJson(const ImportPreview &p, bool applied)
{
    QJsonArray added, changed, removed, problems, people, places;
    for (const ItemChange &c : p.changes)
        (c.kind == ItemChange::Kind::Added ? added : c.kind == ItemChange::Kind::Changed ? changed : removed)
            .append(scheduleChangeJson(c));
    for (const calendar::Problem &problem : p.problems)
        problems.append(QJsonObject{{QStringLiteral("severity"), problem.isError() ? "error" : "warning"},
                                    {QStringLiteral("file"), problem.file},
                                    {QStringLiteral("uid"), problem.uid},
                                    {QStringLiteral("summary"), problem.summary},
                                    {QStringLiteral("date"), problem.date},
                                    {QStringLiteral("message"), problem.message}});
    const auto unmatched = [](const std::vector<calendar::Unmatched> &list, QJsonArray &out) {
        for (const calendar::Unmatched &u : list)
            out.append(QJsonObject{{QStringLiteral("key"), u.key}, {QStringLiteral("summary"), u.summary},
                                   {QStringLiteral("uid"), u.uid}, {QStringLiteral("date"), u.date},
                                   {QStringLiteral("events"), u.events}});
    };
    unmatched(p.unmatchedPeople, people);
    unmatched(p.unmatchedPlaces, places);
    return {{QStringLiteral("added"), added},         {QStringLiteral("changed"), changed},
            {QStringLiteral("removed"), removed},     {QStringLiteral("unchanged"), p.unchanged},
            {QStringLiteral("outside_window"), p.outsideWindow}, {QStringLiteral("problems"), problems},
            {QStringLiteral("unmatched_people"), people}, {QStringLiteral("unmatched_places"), places},
            {QStringLiteral("applied"), applied}};
}

void printImportPreview(Context &ctx, const ImportPreview &p)
{
    static const char *marks[] = {"+", "~", "-"};
    for (const ItemChange &c : p.changes)
        ctx.out() << marks[int(c.kind)] << ' ' << c.resident << " (" << c.residentName << "): " << c.title << ", "
                  << c.when << ", " << c.detail << '\n';
}

/// The home to import into: the HOME file or --db/--home, validated (faults end the run).
struct ImportTarget
{
    doc::HomeDocument document;
    std::unique_ptr<store::Store> db;
    QString storedName;
    qint64 version = 0;
};

ImportTarget readImportTarget(Context &ctx)
{
    ImportTarget t;
    if (ctx.isSet(QStringLiteral("db"))) {
        t.storedName = requireHome(ctx);
        t.db = openStore(ctx, Access::Write);
        store::StoredHome stored = storeCall([&] { return t.db->loadHome(t.storedName); });
        t.document = std::move(stored.document);
        t.version = stored.version;
        QStringList faults;
        for (const Issue &issue : doc::checkHome(t.document))
            if (issue.isError())
                faults << ctx.homeName() + QStringLiteral(": ") + issueText(issue);
        if (!faults.isEmpty())
            throw CommandExit::input(faults);
        return t;
    }
    t.document = ctx.loadHome(Date{}).document;
    return t;
}

int scheduleImportCommand(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addPositional(QStringLiteral("FILE…"), QStringLiteral("calendars to import: .ics (iCalendar) or .csv"), true);
    ctx.addValueOption(kScheduleMapping, QStringLiteral("M"),
                       QStringLiteral("a mapping file (JSON, see docs/calendars.md); default: the home's own musb.calendar"));
    ctx.addValueOption(kScheduleOutput, QStringLiteral("HOME2"), QStringLiteral("write the imported home here (default: HOME in place)"));
    ctx.addFlag(QStringLiteral("dry-run"), QStringLiteral("show what would change, write nothing"));
    ctx.addValueOption(QStringLiteral("date"), QStringLiteral("YYYY-MM-DD"),
                       QStringLiteral("the first day the import covers (default today)"));
    ctx.addValueOption(kScheduleDays, QStringLiteral("N"), QStringLiteral("how many days it covers (default 56)"));
    ctx.addValueOption(QStringLiteral("time-zone"), QStringLiteral("NAME"),
                       QStringLiteral("set the home's time zone (IANA, e.g. Europe/Berlin) and keep it with the home"));
    ctx.addJsonOption();
    ctx.parse();
    const QStringList files = ctx.positional();
    if (files.isEmpty())
        throw CommandExit::usage(QStringLiteral("name at least one calendar FILE to import"));
    if (ctx.isSet(kScheduleOutput) && ctx.isSet(QStringLiteral("db")))
        throw CommandExit::usage(QStringLiteral("--output writes a home file; with --db the home is saved in the database"));
    const calendar::ImportWindow window{ctx.date(), ctx.integer(kScheduleDays, 56, 1)};
    if (window.days > 3660)
        throw CommandExit::usage(QStringLiteral("--days is at most 3660 (ten years)"));

    QStringList faults;
    std::optional<calendar::CalendarMapping> mapping;
    if (ctx.isSet(kScheduleMapping))
        mapping = calendar::readMappingFile(ctx.value(kScheduleMapping), &faults);
    std::vector<calendar::ImportSource> sources;
    for (const QString &file : files) {
        QString error;
        if (auto source = calendar::readImportSource(file, &error))
            sources.push_back(std::move(*source));
        else
            faults << error;
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);

    ImportTarget target = readImportTarget(ctx);
    if (ctx.isSet(QStringLiteral("time-zone"))) {
        const QString zone = ctx.value(QStringLiteral("time-zone"));
        if (!calendar::isKnownTimeZone(zone))
            throw CommandExit::input(QStringLiteral("--time-zone “%1” is not a known IANA time zone").arg(zone));
        calendar::setTimeZone(target.document, zone);
    }
    const ImportPreview preview = calendar::previewImport(target.document, sources, {mapping, window});
    QStringList errors;
    for (const calendar::Problem &p : preview.problems)
        if (p.isError())
            errors << p.text();
        else
            ctx.err() << "warning: " << p.text() << '\n';
    if (errors.isEmpty())
        for (const Issue &issue : doc::checkHome(preview.result))
            if (issue.isError())
                errors << ctx.homeName() + QStringLiteral(" after the import: ") + issueText(issue);
    const bool apply = errors.isEmpty() && !ctx.isSet(QStringLiteral("dry-run"));
    if (apply) {
        if (target.db) {
            storeCall([&] { return target.db->saveHome(target.storedName, preview.result, target.version); });
        } else {
            const QString path = ctx.isSet(kScheduleOutput) ? ctx.value(kScheduleOutput) : ctx.homeName();
            QString error;
            if (!doc::saveHomeFile(preview.result, path, &error))
                throw CommandExit::input(path + QStringLiteral(": ") + error);
        }
    }
    if (ctx.json())
        ctx.writeJson(importPreviewJson(preview, apply));
    else
        printImportPreview(ctx, preview);
    if (!errors.isEmpty()) {
        errors << QStringLiteral("nothing was imported");
        throw CommandExit::input(errors);
    }
    if (!ctx.json())
        ctx.out() << preview.count(ItemChange::Kind::Added) << " added, " << preview.count(ItemChange::Kind::Changed)
                  << " changed, " << preview.count(ItemChange::Kind::Removed) << " removed, " << preview.unchanged
                  << " unchanged, " << preview.outsideWindow << " outside " << qs(window.from.toString()) << "…"
                  << qs(window.last().toString()) << (apply ? "" : " (dry run: nothing written)") << '\n';
    return ExitOk;
}

void writeScheduleFile(Context &ctx, const QString &path, const QByteArray &bytes)
{
    if (path == u"-") {
        ctx.out() << QString::fromUtf8(bytes);
        return;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        throw CommandExit::input(path + QStringLiteral(": cannot write it: ") + file.errorString());
}

int scheduleExportCommand(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addValueOption(QStringLiteral("resident"), QStringLiteral("ID"), QStringLiteral("only this resident (default everyone)"));
    ctx.addValueOption(QStringLiteral("ics"), QStringLiteral("F"), QStringLiteral("write iCalendar here (- for stdout)"));
    ctx.addValueOption(QStringLiteral("csv"), QStringLiteral("F"), QStringLiteral("write CSV here (- for stdout)"));
    ctx.addValueOption(QStringLiteral("date"), QStringLiteral("YYYY-MM-DD"),
                       QStringLiteral("recurring items start on or before this day (default today)"));
    ctx.parse();
    if (!ctx.isSet(QStringLiteral("ics")) && !ctx.isSet(QStringLiteral("csv")))
        throw CommandExit::usage(QStringLiteral("say where to write: --ics F or --csv F"));
    const Date anchor = ctx.date();
    const LoadedHome loaded = ctx.loadHome(anchor);
    const QString resident = ctx.value(QStringLiteral("resident"));
    if (!resident.isEmpty() && !loaded.home().findResident(resident.toStdString()))
        throw CommandExit::input(QStringLiteral("%1: there is no resident %2").arg(ctx.homeName(), resident));
    if (ctx.isSet(QStringLiteral("ics"))) {
        const QString zone = calendar::timeZoneOf(loaded.document);
        if (!calendar::isKnownTimeZone(zone))
            throw CommandExit::input(QStringLiteral("%1: the home's time zone “%2” is not a known IANA time zone")
                                         .arg(ctx.homeName(), zone));
        writeScheduleFile(ctx, ctx.value(QStringLiteral("ics")), calendar::writeICalendar(loaded.document, {resident, anchor}));
    }
    if (ctx.isSet(QStringLiteral("csv")))
        writeScheduleFile(ctx, ctx.value(QStringLiteral("csv")), calendar::writeCsv(loaded.document, resident));
    return ExitOk;
}

int scheduleTemplateCommand(Context &ctx)
{
    ctx.addPositional(QStringLiteral("FILE"), QStringLiteral("where to write the CSV template (- for stdout)"));
    ctx.parse();
    const QString path = ctx.positional().value(0);
    if (path.isEmpty())
        throw CommandExit::usage(QStringLiteral("name the FILE to write"));
    writeScheduleFile(ctx, path, calendar::csvTemplate());
    return ExitOk;
}

const Subcommand kScheduleSubcommands[] = {
    {"import", "HOME FILE… [--mapping M] [--output HOME2 | --db DB --home NAME] [--dry-run] [--date D] [--days N]",
     "Import schedules from calendars (.ics, .csv): updates what an earlier import brought, keeps hand-typed items.",
     scheduleImportCommand},
    {"export", "HOME [--resident ID] --ics F | --csv F [--date D]",
     "Write the schedules as iCalendar or CSV, with ids, so that they read back without a mapping.", scheduleExportCommand},
    {"template", "FILE", "Write a CSV template to fill in.", scheduleTemplateCommand},
};

void printScheduleUsage(QTextStream &stream)
{
    stream << "Usage: musb schedule COMMAND [options]\n\nCommands:\n";
    for (const Subcommand &s : kScheduleSubcommands)
        stream << "  " << QString::fromLatin1(s.name).leftJustified(9) << s.synopsis << "\n      " << s.description << '\n';
}

} // namespace

int scheduleCommand(Context &ctx)
{
    return runSubcommand(ctx, QStringLiteral("schedule"), kScheduleSubcommands, &printScheduleUsage);
}

} // namespace musb::command
