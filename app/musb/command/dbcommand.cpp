// `musb db init|import|export|list|forget` (SPEC §8, §10): the care home's database.

#include "command/context.h"
#include "command/storeaccess.h"
#include "command/subcommand.h"

#include "document/homefile.h"
#include "document/mapunderlay.h"
#include "store/store.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>

namespace musb::command {

namespace {

using store::Store;

QString homeText(const Home &home)
{
    return QStringLiteral("%1 regions, %2 residents").arg(home.regions.size()).arg(home.residents.size());
}

QString when(const QDateTime &time)
{
    return time.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

int initCommand(Context &ctx)
{
    addDatabaseOptions(ctx, false);
    ctx.addValueOption(QStringLiteral("retention-days"), QStringLiteral("N"),
                       QStringLiteral("keep detections and plans N days (a setting of the database; default 30)"));
    ctx.addJsonOption();
    ctx.parse();
    const int retention = ctx.integer(QStringLiteral("retention-days"), -1, 0);
    const std::unique_ptr<Store> db = openStore(ctx, Access::Create);
    if (retention >= 0)
        storeCall([&] { db->setRetentionDays(retention); });
    const int before = db->openedVersion();
    const int now = storeCall([&] { return db->schemaVersion(); });
    const QString state = before == 0     ? QStringLiteral("created")
                          : before == now ? QStringLiteral("up to date")
                                          : QStringLiteral("upgraded from version %1").arg(before);
    const int days = storeCall([&] { return db->retentionDays(); });
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("database"), db->display()},
                       {QStringLiteral("schema_version"), now},
                       {QStringLiteral("previous_version"), before},
                       {QStringLiteral("retention_days"), days}});
        return ExitOk;
    }
    ctx.out() << db->display() << ": schema version " << now << ", " << state << "; detections and plans are kept "
              << days << " days\n";
    return ExitOk;
}

int importCommand(Context &ctx)
{
    addDatabaseOptions(ctx, false);
    ctx.addPositional(QStringLiteral("FILE"), QStringLiteral("the home file to import"));
    ctx.addFlag(QStringLiteral("replace"), QStringLiteral("overwrite a home of the same name"));
    ctx.addJsonOption();
    ctx.parse();
    const QString file = ctx.positional().value(0);
    doc::LoadResult loaded = doc::loadHomeFile(file);
    if (loaded.document)
        for (Issue &issue : doc::checkHome(*loaded.document))
            loaded.issues.push_back(std::move(issue));
    QStringList faults;
    for (const Issue &issue : loaded.issues) {
        if (issue.isError())
            faults << file + QStringLiteral(": ") + issueText(issue);
        else
            ctx.printWarning(file, issue);
    }
    if (!loaded.document || !faults.isEmpty())
        throw CommandExit::input(faults.isEmpty() ? QStringList{file + QStringLiteral(": the home could not be read")} : faults);
    doc::HomeDocument &home = *loaded.document;

    store::ImportOptions options;
    options.replace = ctx.isSet(QStringLiteral("replace"));
    if (!home.mapPath.isEmpty()) {
        QString why;
        options.map = doc::readMapUnderlay(file, home.mapPath, &why);
        if (!options.map)
            ctx.printWarning(file, Issue::warning("musb.map", (why + QStringLiteral("; imported without its map")).toStdString()));
    }
    for (const QString &why : doc::readLevelMaps(home, file))
        ctx.printWarning(file, Issue::warning("musb.levels", (why + QStringLiteral("; imported without that map")).toStdString()));

    const std::unique_ptr<Store> db = openStore(ctx, Access::Create);
    const QString name = qs(home.home.name);
    const bool existed = storeCall([&] { return db->hasHome(name); });
    if (existed && !options.replace)
        throw CommandExit::input(QStringLiteral("%1 already holds a home named \"%2\": add --replace to overwrite it")
                                     .arg(db->display(), name));
    QElapsedTimer timer;
    timer.start();
    const qint64 version = storeCall([&] { return db->importHome(home, options); });
    const double ms = double(timer.nsecsElapsed()) / 1e6;
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("database"), db->display()}, {QStringLiteral("home"), name},
                       {QStringLiteral("version"), version}, {QStringLiteral("regions"), int(home.home.regions.size())},
                       {QStringLiteral("residents"), int(home.home.residents.size())},
                       {QStringLiteral("map"), bool(options.map)}, {QStringLiteral("ms"), ms}});
        return ExitOk;
    }
    ctx.out() << (existed ? "replaced" : "imported") << " \"" << name << "\" in " << db->display() << " (version "
              << version << ", " << homeText(home.home) << (options.map ? ", with its map" : "") << ") in "
              << QString::number(ms, 'f', 1) << " ms\n";
    return ExitOk;
}

/// Each level's map copy goes beside the output as musb.map's does, under the level's id
/// (SPEC §14); a level whose map the database holds no copy of keeps its path, with a warning.
/// Returns how many were written.
int placeLevelMaps(Context &ctx, doc::HomeDocument &home, const QString &output)
{
    int written = 0;
    for (musb::Level &level : home.home.levels) {
        if (level.map.empty())
            continue;
        const auto copy = home.levelMaps.constFind(qs(level.id));
        if (copy == home.levelMaps.cend() || copy->image.isEmpty()) {
            ctx.printWarning(output, Issue::warning("musb.levels", QStringLiteral("the database holds no copy of the map %1 "
                                                                                 "of level %2: the home file names it as it is")
                                                                       .arg(qs(level.map), qs(level.id))
                                                                       .toStdString()));
            continue;
        }
        QString error;
        const std::optional<QString> path = doc::writeMapBeside(output, *copy, &error, qs(level.id));
        if (!path)
            throw CommandExit::input(output + QStringLiteral(": ") + error);
        level.map = path->toStdString();
        ++written;
    }
    home.levelMaps.clear();
    return written;
}

int exportCommand(Context &ctx)
{
    addDatabaseOptions(ctx, true);
    ctx.addValueOption(QStringLiteral("output"), QStringLiteral("FILE"), QStringLiteral("the home file to write"));
    ctx.addJsonOption();
    ctx.parse();
    const QString name = requireHome(ctx);
    const QString output = ctx.required(QStringLiteral("output"));
    ctx.checkOutputs({"output"}); // as every output: a missing folder is a fault, not made
    const std::unique_ptr<Store> db = openStore(ctx, Access::Read);
    const store::StoredHome stored = storeCall([&] { return db->loadHome(name); });
    // The map goes beside the output under a name of its own: never outside the chosen folder,
    // never over the home's original map files, never an older export's copy.
    doc::HomeDocument home = stored.document;
    QString error;
    const bool map = home.map && !home.map->image.isEmpty();
    if (map) {
        const std::optional<QString> written = doc::writeMapBeside(output, *home.map, &error);
        if (!written)
            throw CommandExit::input(output + QStringLiteral(": ") + error);
        home.mapPath = *written;
    } else if (!home.mapPath.isEmpty()) {
        ctx.printWarning(output, Issue::warning("musb.map", QStringLiteral("the database holds no copy of the map %1: "
                                                                          "the home file names it as it is")
                                                                .arg(home.mapPath)
                                                                .toStdString()));
    }
    const int levelMaps = placeLevelMaps(ctx, home, output);
    if (!doc::saveHomeFile(home, output, &error))
        throw CommandExit::input(output + QStringLiteral(": ") + error);
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("home"), name}, {QStringLiteral("version"), stored.version},
                       {QStringLiteral("level_maps"), levelMaps},
                       {QStringLiteral("output"), QFileInfo(output).absoluteFilePath()}, {QStringLiteral("map"), bool(map)}});
        return ExitOk;
    }
    ctx.out() << "exported \"" << name << "\" (version " << stored.version << ", " << homeText(stored.document.home)
              << ") to " << output << (map ? " with its map" : "")
              << (levelMaps > 0 ? QStringLiteral(" and %1 %2").arg(levelMaps).arg(levelMaps == 1 ? "level map" : "level maps")
                                 : QString()) << '\n';
    return ExitOk;
}

int listCommand(Context &ctx)
{
    addDatabaseOptions(ctx, false);
    ctx.addJsonOption();
    ctx.parse();
    const std::unique_ptr<Store> db = openStore(ctx, Access::Read);
    const std::vector<store::HomeSummary> homes = storeCall([&] { return db->homes(); });
    if (ctx.json()) {
        QJsonArray list;
        for (const store::HomeSummary &h : homes)
            list.append(QJsonObject{{QStringLiteral("name"), h.name}, {QStringLiteral("version"), h.version},
                                    {QStringLiteral("regions"), h.regions}, {QStringLiteral("residents"), h.residents},
                                    {QStringLiteral("updated_by"), h.updatedBy},
                                    {QStringLiteral("updated_at"), h.updatedAt.toString(Qt::ISODate)}});
        ctx.writeJson({{QStringLiteral("database"), db->display()},
                       {QStringLiteral("schema_version"), storeCall([&] { return db->schemaVersion(); })},
                       {QStringLiteral("retention_days"), storeCall([&] { return db->retentionDays(); })},
                       {QStringLiteral("homes"), list}});
        return ExitOk;
    }
    ctx.out() << db->display() << ": " << homes.size() << (homes.size() == 1 ? " home\n" : " homes\n");
    for (const store::HomeSummary &h : homes)
        ctx.out() << "  " << h.name << "  (version " << h.version << ", " << h.regions << " regions, " << h.residents
                  << " residents; saved by " << h.updatedBy << " at " << when(h.updatedAt) << ")\n";
    return ExitOk;
}

int forgetCommand(Context &ctx)
{
    addDatabaseOptions(ctx, true);
    ctx.addPositional(QStringLiteral("RESIDENT"), QStringLiteral("the resident's id"));
    ctx.addJsonOption();
    ctx.parse();
    const QString name = requireHome(ctx);
    const QString resident = ctx.positional().value(0);
    const std::unique_ptr<Store> db = openStore(ctx, Access::Write);
    const store::Forgotten gone = storeCall([&] { return db->forget(name, resident); });
    if (ctx.json()) {
        ctx.writeJson({{QStringLiteral("home"), name}, {QStringLiteral("resident"), resident},
                       {QStringLiteral("removed_from_home"), gone.resident}, {QStringLiteral("detections"), gone.detections},
                       {QStringLiteral("learned"), gone.learned}, {QStringLiteral("plans"), gone.plans}});
        return ExitOk;
    }
    ctx.out() << "forgot " << resident << " in \"" << name << "\": "
              << (gone.resident ? "removed from the home with their schedule and absences, " : "")
              << gone.detections << (gone.detections == 1 ? " detection, " : " detections, ")
              << (gone.learned ? "their learned behaviour, " : "") << gone.plans << (gone.plans == 1 ? " plan\n" : " plans\n");
    return ExitOk;
}

/// The nested subcommands of `musb db`.
constexpr Subcommand kDbSubcommands[] = {
    {"init", "[--db DB] [--retention-days N]", "Create an empty database (schema only), or upgrade one.", &initCommand},
    {"import", "[--db DB] FILE [--replace]", "Import a home file; a name that exists needs --replace.", &importCommand},
    {"export", "[--db DB] --home NAME --output FILE", "Write a home to a home file (and its map).", &exportCommand},
    {"list", "[--db DB]", "List the homes in the database.", &listCommand},
    {"forget", "[--db DB] --home NAME RESIDENT",
     "Remove everything about one resident: schedule, detections, learned behaviour, plans.", &forgetCommand},
};

void printDbUsage(QTextStream &stream)
{
    stream << "Usage: musb db COMMAND [options]\nThe care home's database: an SQLite file or a postgresql:// URL.\n\n";
    for (const Subcommand &sub : kDbSubcommands)
        stream << "  musb db " << QString::fromLatin1(sub.name).leftJustified(7) << ' ' << sub.synopsis << "\n      "
               << sub.description << '\n';
}

} // namespace

int dbCommand(Context &ctx)
{
    return runSubcommand(ctx, QStringLiteral("db"), kDbSubcommands, &printDbUsage);
}

} // namespace musb::command
