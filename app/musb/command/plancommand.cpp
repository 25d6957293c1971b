// `musb plan HOME --find … --at … --deadline …` (SPEC §10): the robot's search plan, as a table,
// as JSON, and as images.

#include "command/context.h"
#include "command/planneroption.h"
#include "planning/searchplanner.h"

#include "document/planjson.h"
#include "rendering/planrenderer.h"
#include "document/plansequence.h"
#include "planning/planner.h"
#include "planning/planningcontext.h"

#include <QStringList>

namespace musb::command {

namespace {

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addQueryOptions();
    addPlannerOption(ctx);
    ctx.addDateOption();
    ctx.addValueOption(QStringLiteral("h-drives"), QStringLiteral("on|off"), QStringLiteral("h of Eq. 20 for drives (SPEC §6); off = the literal paper"));
    ctx.addJsonOption();
    ctx.addValueOption(QStringLiteral("png"), QStringLiteral("FILE"), QStringLiteral("draw the plan into a PNG image"));
    ctx.addValueOption(QStringLiteral("svg"), QStringLiteral("FILE"), QStringLiteral("draw the plan into an SVG image"));
    ctx.addValueOption(QStringLiteral("pdf"), QStringLiteral("FILE"), QStringLiteral("draw the plan into a PDF"));
    ctx.addValueOption(QStringLiteral("time"), QStringLiteral("TIME"), QStringLiteral("time of the images' heatmap (default --at)"));
    ctx.addValueOption(QStringLiteral("level"), QStringLiteral("ID"),
                       QStringLiteral("draw this level of a building only (default: every level side by side)"));
}

/// One row of the human table: a search, a run of rests, or a route of consecutive drives.
struct Row final
{
    doc::PlanSequence first;
    Seconds end = 0;
    int steps = 0;
    int length = 0;
    Real reward = 0;
    QStringList route; ///< regions passed by the drives, origin first
};

std::vector<Row> rows(const Plan &plan, const Floor &floor)
{
    std::vector<Row> result;
    for (const doc::PlanSequence &s : doc::planSequences(plan)) {
        // Drives join into one route; each lift ride is a row of its own (SPEC §14).
        const bool extend = !result.empty() && s.kind == ActionKind::Drive && s.connector < 0
                            && result.back().first.kind == ActionKind::Drive && result.back().first.connector < 0
                            && !result.back().first.isCut();
        if (s.connector >= 0) {
            const QString ride = qs(floor.connectorName(s.connector)) + QStringLiteral(", ")
                                 + qs(floor.levelName(floor.level(s.region))) + QStringLiteral(" → ")
                                 + qs(floor.levelName(floor.level(s.to)));
            result.push_back(Row{s, s.end, s.steps, s.length, s.reward, {ride}});
            continue;
        }
        if (!extend)
            result.push_back(Row{s, s.end, 0, 0, 0, {qs(floor.regionId(s.region))}});
        Row &row = result.back();
        row.end = s.end;
        row.steps += s.steps;
        row.length += s.length;
        row.reward += s.reward;
        if (s.kind == ActionKind::Drive)
            row.route << qs(floor.regionId(s.to));
        row.first.steps = s.steps; // the row is cut when its last sequence is
        row.first.length = s.length;
    }
    return result;
}

void printHeader(QTextStream &out, const Plan &plan, const Precomputation &pre, PlannerId kind)
{
    QStringList names;
    for (int r : plan.residents)
        names << qs(pre.home().residents[static_cast<size_t>(r)].id);
    // The literal planner's output stays as it was; any other names itself.
    out << (kind == PlannerId::Musb ? QStringLiteral("Plan") : QStringLiteral("Plan (%1)").arg(qs(planners::info(kind).name)))
        << ": find " << names.join(QStringLiteral(", ")) << " on " << qs(plan.query.date.toString())
        << " from " << timeString(plan.query.start) << " to " << timeString(plan.query.deadline)
        << ", starting in " << qs(pre.floor().regionId(plan.from)) << '\n'
        << "  H = " << plan.steps << " steps of " << plan.dt << " s, value " << QString::number(plan.value, 'g', 8)
        << "; pre-computation " << QString::number(pre.milliseconds(), 'f', 1) << " ms, plan "
        << QString::number(plan.planMs, 'f', 1) << " ms\n\n";
}

void printSequences(QTextStream &out, const Plan &plan, const Floor &floor)
{
    out << "  " << QStringLiteral("time").leftJustified(19) << QStringLiteral("action").leftJustified(8)
        << QStringLiteral("region").leftJustified(40) << QStringLiteral("steps").rightJustified(7)
        << QStringLiteral("reward").rightJustified(12) << '\n';
    for (const Row &row : rows(plan, floor)) {
        const bool cut = row.first.isCut();
        QString steps = QString::number(row.steps);
        if (cut)
            steps += u'/' + QString::number(row.length);
        QString where = row.route.join(QStringLiteral(" → "));
        if (where.size() > 40 && row.route.size() > 2)
            where = row.route.constFirst() + QStringLiteral(" → … → ") + row.route.constLast()
                    + QStringLiteral(" (%1 drives)").arg(row.route.size() - 1);
        out << "  " << (timeString(row.first.start) + QStringLiteral("–") + timeString(row.end)).leftJustified(19)
            << QString::fromLatin1(doc::actionName(row.first.kind, row.first.connector)).leftJustified(8)
            << where.leftJustified(40)
            << steps.rightJustified(7) << QString::number(row.reward, 'g', 4).rightJustified(12)
            << (cut ? "  (cut at the deadline)" : "") << '\n';
    }
}

void printVisits(QTextStream &out, const Plan &plan, const Floor &floor)
{
    out << "\nVisits (" << plan.visits.size() << "; * searched):\n ";
    int column = 1;
    for (const Visit &v : plan.visits) {
        const QString item = QLatin1Char(' ') + qs(floor.regionId(v.region)) + (v.searchStart ? QStringLiteral("*") : QString())
                             + QLatin1Char(' ') + timeString(v.arrive).left(5);
        if (column + item.size() > 96) {
            out << "\n ";
            column = 1;
        }
        out << item;
        column += int(item.size());
    }
    out << '\n';
}

void printWarnings(QTextStream &out, const Plan &plan)
{
    if (plan.warnings.empty())
        return;
    out << "\nWarnings:\n";
    for (const Issue &issue : plan.warnings)
        out << "  warning: " << issueText(issue) << '\n';
}

void writeImages(Context &ctx, const Plan &plan, const Precomputation &pre)
{
    const std::pair<const char *, doc::ImageFormat> kinds[] = {
        {"png", doc::ImageFormat::Png}, {"svg", doc::ImageFormat::Svg}, {"pdf", doc::ImageFormat::Pdf}};
    doc::PlanRenderer renderer;
    renderer.setHome(pre.home(), pre.floor());
    renderer.setPlan(&plan);
    if (ctx.isSet(QStringLiteral("time")))
        renderer.setTime(ctx.time(QStringLiteral("time")));
    if (ctx.isSet(QStringLiteral("level"))) {
        const QString id = ctx.value(QStringLiteral("level"));
        const int level = pre.home().levelIndex(id.toStdString());
        if (id.isEmpty() || level < 0) {
            QStringList known;
            for (int l = 0; l < pre.floor().levelCount(); ++l)
                known << qs(pre.floor().levelId(l));
            throw CommandExit::input({QStringLiteral("--level: the home has no level '%1' (its levels: %2)")
                                          .arg(id, known.join(QStringLiteral(", ")))});
        }
        renderer.setLevel(level);
    }
    QStringList faults;
    for (const auto &[option, format] : kinds) {
        const QString name = QString::fromLatin1(option);
        QString error;
        if (ctx.isSet(name) && !doc::writePlanImage(renderer, ctx.value(name), format, &error))
            faults << ctx.value(name) + QStringLiteral(": ") + error;
    }
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
}

} // namespace

int planCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    // Usage faults first (exit 2), then what does not hold (exit 1).
    const Date date = ctx.date();
    ctx.checkQueryUsage();
    const bool hDrives = ctx.onOff(QStringLiteral("h-drives"), true);
    const PlannerId kind = plannerOption(ctx);
    if (ctx.isSet(QStringLiteral("time")))
        ctx.time(QStringLiteral("time"));
    ctx.checkOutputs({"png", "svg", "pdf"});
    LoadedHome loaded = ctx.loadHome(date);
    Home &home = loaded.document.home;
    home.params.hDrives = hDrives;
    const Query query = ctx.query(loaded, date);

    PlanningContext planning(home, loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    SearchPlanner planner(pre, kind);
    const Plan plan = planner.plan(query);

    writeImages(ctx, plan, pre);
    if (ctx.json()) {
        QJsonObject json = doc::planToJson(plan, pre.floor(), pre.milliseconds(), loaded.warnings);
        if (kind != PlannerId::Musb) {
            json.insert(QStringLiteral("strategy"), qs(planners::info(kind).name));
            if (const auto rest = doc::trailingRest(plan))
                json.insert(QStringLiteral("rests_from"), timeString(*rest));
        }
        ctx.writeJson(json);
        return ExitOk;
    }
    printHeader(ctx.out(), plan, pre, kind);
    printSequences(ctx.out(), plan, pre.floor());
    // The literal planner's output stays as it was; the others say what a long last rest means.
    if (const auto rest = doc::trailingRest(plan); rest && kind != PlannerId::Musb)
        ctx.out() << "\n  From " << timeString(*rest).left(5)
                  << " the plan rests: by then it expects to have found whom it can.\n"
                     "  Following the search, the robot replans after every look and every sighting, so whoever\n"
                     "  is still missing then is looked for again.\n";
    printVisits(ctx.out(), plan, pre.floor());
    printWarnings(ctx.out(), plan);
    return ExitOk;
}

} // namespace musb::command
