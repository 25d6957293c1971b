// `musb experiment HOME` (SPEC §7, §10): the paper's comparison of M-USB with the Weighted Informed
// Walk and the Random Walk — Table 2, the success rates of Fig. 5, a CSV of every run and a chart.

#include "command/context.h"
#include "command/experimentdays.h"

#include "rendering/experimentchart.h"
#include "simulation/experiment.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/strategy.h"
#include "planning/planningcontext.h"

#include <QFile>
#include <QJsonArray>
#include <QSaveFile>

#include <chrono>
#include <unistd.h>
#include <cmath>

namespace musb::command {

namespace {

void declareOptions(Context &ctx)
{
    ctx.addHomeOptions();
    ctx.addWorldOptions();
    ctx.addValueOption(QStringLiteral("runs"), QStringLiteral("N"), QStringLiteral("runs per N and deadline"), QStringLiteral("20"));
    ctx.addValueOption(QStringLiteral("n"), QStringLiteral("LIST"), QStringLiteral("numbers of residents to find"), QStringLiteral("5,10,15"));
    ctx.addValueOption(QStringLiteral("deadlines"), QStringLiteral("LIST"), QStringLiteral("deadlines in minutes after --at"),
                       QStringLiteral("10,20,30,45,60,90,120"));
    ctx.addValueOption(QStringLiteral("at"), QStringLiteral("TIME"), QStringLiteral("start of every query"), QStringLiteral("13:30"));
    ctx.addValueOption(QStringLiteral("from"), QStringLiteral("REGION"), QStringLiteral("the robot's start (default robot.start_region)"));
    ctx.addValueOption(QStringLiteral("strategies"), QStringLiteral("LIST"),
                       QStringLiteral("of %1").arg(qs(planners::describe())),
                       QStringLiteral("musb,wiw,random"));
    ctx.addValueOption(QStringLiteral("seed"), QStringLiteral("S"), QStringLiteral("the experiment's seed; every run's derives from it"), QStringLiteral("1"));
    ctx.addValueOption(QStringLiteral("threads"), QStringLiteral("N"), QStringLiteral("worker threads (default: all cores); the results do not depend on it"));
    ctx.addValueOption(QStringLiteral("csv"), QStringLiteral("FILE"), QStringLiteral("one row per run"));
    ctx.addValueOption(QStringLiteral("png"), QStringLiteral("FILE"), QStringLiteral("the success rates as a chart (Fig. 5)"));
    ctx.addValueOption(QStringLiteral("staff-sightings"), QStringLiteral("K"),
                       QStringLiteral("K staff sightings of true positions in the hour before each search (SPEC §15)"), QStringLiteral("0"));
    ctx.addValueOption(QStringLiteral("days"), QStringLiteral("D"),
                       QStringLiteral("run the grid on D days from --date in a home that learns each night (SPEC §15)"));
    ctx.addValueOption(QStringLiteral("learn"), QStringLiteral("LIST"),
                       QStringLiteral("with --days: the strategies that also run as <name>+learned"), QStringLiteral("musb-belief"));
    ctx.addValueOption(QStringLiteral("min-days"), QStringLiteral("N"),
                       QStringLiteral("with --days: a weekday's own table once that weekday was learned N times"),
                       QStringLiteral("the home's learned_min_days, 3 unless it says"));
    ctx.addDateOption();
    ctx.addJsonOption();
}

std::vector<std::string> strategies(const Context &ctx)
{
    std::vector<std::string> chosen;
    for (const QString &s : ctx.list(QStringLiteral("strategies"))) {
        if (!planners::find(s.toStdString()))
            throw CommandExit::usage(QStringLiteral("--strategies: unknown strategy '%1' (known: %2)").arg(s, qs(planners::namesText())));
        chosen.push_back(s.toStdString());
    }
    if (chosen.empty())
        throw CommandExit::usage(QStringLiteral("--strategies is empty"));
    return chosen;
}

QJsonObject toJson(const ExperimentResult &r)
{
    QJsonArray rows;
    for (const ExperimentCell &c : r.cells)
        rows.append(QJsonObject{{QStringLiteral("strategy"), qs(c.strategy)},
                                {QStringLiteral("n"), c.n},
                                {QStringLiteral("deadline_min"), c.deadlineMin},
                                {QStringLiteral("runs"), c.runs},
                                {QStringLiteral("success_rate"), c.successRate},
                                {QStringLiteral("success_rate_se"), c.successRateSe},
                                {QStringLiteral("mean_search_time_min"), jsonNumber(c.meanSearchTimeMin)},
                                {QStringLiteral("visited_regions"), c.visitedRegions},
                                {QStringLiteral("censored_time_min"), jsonNumber(c.censoredTimeMin)}});
    QJsonArray table2;
    for (const Table2Row &t : r.table2)
        table2.append(QJsonObject{{QStringLiteral("strategy"), qs(t.strategy)},
                                  {QStringLiteral("n"), t.n},
                                  {QStringLiteral("mean_search_time_min"), jsonNumber(t.meanSearchTimeMin)},
                                  {QStringLiteral("visited_regions"), t.visitedRegions},
                                  {QStringLiteral("success_rate"), t.successRate},
                                  {QStringLiteral("censored_time_min"), jsonNumber(t.censoredTimeMin)}});
    QJsonObject timing;
    for (const StrategyTiming &t : r.timing)
        timing.insert(qs(t.strategy), QJsonObject{{QStringLiteral("plans"), t.plans},
                                                  {QStringLiteral("plan_ms_mean"), t.meanMs},
                                                  {QStringLiteral("plan_ms_p95"), t.p95Ms}});
    return {{QStringLiteral("rows"), rows},
            {QStringLiteral("table2"), table2},
            {QStringLiteral("runs"), int(r.runs.size())},
            {QStringLiteral("seed"), seedJson(r.options.seed)},
            {QStringLiteral("plans"), r.plans},
            {QStringLiteral("precompute_ms"), r.precomputeMs},
            {QStringLiteral("mean_plan_ms"), r.meanPlanMs},
            {QStringLiteral("timing"), timing},
            {QStringLiteral("seconds"), r.seconds}};
}

QString cellText(const ExperimentCell &c)
{
    return (QString::number(c.successRate, 'f', 2) + QStringLiteral("±") + QString::number(c.successRateSe, 'f', 2))
        .rightJustified(11);
}

void printSuccessRates(QTextStream &out, const ExperimentResult &r)
{
    out << "Success rate (Fig. 5): share of the queried found by the deadline, mean ± standard error of "
        << r.options.runs << " runs\n";
    for (int n : r.options.ns) {
        out << "  N = " << QString::number(n).leftJustified(8);
        for (int d : r.options.deadlinesMin)
            out << QStringLiteral("%1 min").arg(d).rightJustified(11);
        out << QStringLiteral("mean").rightJustified(8) << '\n';
        for (const std::string &s : r.options.strategies) {
            out << "    " << qs(s).leftJustified(10);
            for (const ExperimentCell &c : r.cells)
                if (c.strategy == s && c.n == n)
                    out << cellText(c);
            for (const Table2Row &t : r.table2)
                if (t.strategy == s && t.n == n)
                    out << QString::number(t.successRate, 'f', 3).rightJustified(8);
            out << '\n';
        }
    }
}

QString minutes(double m) { return std::isfinite(m) ? QString::number(m, 'f', 1) : QStringLiteral("–"); }

/// The column heads "N=5" … of the options' Ns, 7 wide.
void printNs(QTextStream &out, const ExperimentResult &r)
{
    for (int n : r.options.ns)
        out << QStringLiteral("N=%1").arg(n).rightJustified(7);
}

/// Strategy s's Table 2 rows in the order of the options' Ns, each as cell(row) 7 wide.
template <class Cell>
void printRowCells(QTextStream &out, const ExperimentResult &r, const std::string &s, Cell cell)
{
    for (int n : r.options.ns)
        for (const Table2Row &t : r.table2)
            if (t.strategy == s && t.n == n)
                out << cell(t).rightJustified(7);
}

void printTable2(QTextStream &out, const ExperimentResult &r)
{
    out << "\nTable 2: mean search time per found person (min) | visited regions per run (mean)\n  "
        << QStringLiteral("approach").leftJustified(14);
    printNs(out, r);
    out << "  |";
    printNs(out, r);
    out << '\n';
    for (const std::string &s : r.options.strategies) {
        out << "  " << qs(s).leftJustified(14);
        printRowCells(out, r, s, [](const Table2Row &t) { return minutes(t.meanSearchTimeMin); });
        out << "  |";
        printRowCells(out, r, s, [](const Table2Row &t) { return QString::number(t.visitedRegions, 'f', 1); });
        out << '\n';
    }
    out << "  paper (N = 5, 10, 15):";
    for (const PaperTable2Row &p : paperTable2())
        out << "  " << p.strategy << ' ' << p.timeMin[0] << '/' << p.timeMin[1] << '/' << p.timeMin[2] << " min, "
            << p.regions[0] << '/' << p.regions[1] << '/' << p.regions[2] << " regions;";
    out << '\n';
}

void printCensoredAndTiming(QTextStream &out, const ExperimentResult &r)
{
    out << "\nCensored time to find (min; a resident not found counts as the deadline) | one plan (ms)\n  "
        << QStringLiteral("approach").leftJustified(14);
    printNs(out, r);
    out << "  |" << QStringLiteral("plans").rightJustified(8) << QStringLiteral("mean").rightJustified(8)
        << QStringLiteral("p95").rightJustified(8) << '\n';
    for (const std::string &s : r.options.strategies) {
        out << "  " << qs(s).leftJustified(14);
        printRowCells(out, r, s, [](const Table2Row &t) { return minutes(t.censoredTimeMin); });
        out << "  |";
        for (const StrategyTiming &t : r.timing)
            if (t.strategy == s)
                out << QString::number(t.plans).rightJustified(8) << QString::number(t.meanMs, 'f', 2).rightJustified(8)
                    << QString::number(t.p95Ms, 'f', 2).rightJustified(8);
        out << '\n';
    }
}

void writeOutputs(Context &ctx, const ExperimentResult &result)
{
    QStringList faults;
    if (ctx.isSet(QStringLiteral("csv"))) {
        QSaveFile file(ctx.value(QStringLiteral("csv")));
        const QByteArray csv = QByteArray::fromStdString(result.csv());
        if (!file.open(QIODevice::WriteOnly) || file.write(csv) != csv.size() || !file.commit())
            faults << ctx.value(QStringLiteral("csv")) + QStringLiteral(": ") + file.errorString();
    }
    QString error;
    if (ctx.isSet(QStringLiteral("png")) && !doc::ExperimentChart(result).writePng(ctx.value(QStringLiteral("png")), &error))
        faults << ctx.value(QStringLiteral("png")) + QStringLiteral(": ") + error;
    if (!faults.isEmpty())
        throw CommandExit::input(faults);
}

} // namespace

int experimentCommand(Context &ctx)
{
    declareOptions(ctx);
    ctx.parse();
    ExperimentOptions options;
    options.runs = ctx.integer(QStringLiteral("runs"), 20, 1);
    options.ns = ctx.intList(QStringLiteral("n"), options.ns);
    options.deadlinesMin = ctx.intList(QStringLiteral("deadlines"), options.deadlinesMin);
    if (ctx.isSet(QStringLiteral("at")))
        options.at = ctx.time(QStringLiteral("at")); // else the paper's 13:30
    options.strategies = strategies(ctx);
    options.seed = ctx.seed(QStringLiteral("seed"), 1);
    options.threads = ctx.integer(QStringLiteral("threads"), 0, 1);
    const Date date = ctx.date();
    ctx.checkOutputs({"csv", "png"}); // before the grid, which may take minutes
    const LoadedHome loaded = ctx.loadHome(date);
    const Home &home = loaded.home();
    const std::string from = ctx.region(home, QStringLiteral("from"), home.robotStartRegion);

    PlanningContext planning(home, loaded.learned);
    const Precomputation &pre = *planning.precomputation(date);
    options.from = pre.floor().indexOf(from);
    options.simulation = SimulationOptions::forHome(home);
    ctx.applyWorld(options.simulation.residents);
    options.simulation.staffSightings = ctx.integer(QStringLiteral("staff-sightings"), 0, 0);
    if (ctx.isSet(QStringLiteral("days"))) {
        if (ctx.isSet(QStringLiteral("csv")))
            throw CommandExit::usage(QStringLiteral("--days prints its days (text, --json, --png); --csv is for one day's grid"));
        return experimentDays(ctx, home, date, std::move(options));
    }
    QTextStream &err = ctx.err();
    const auto started = std::chrono::steady_clock::now();
    // On a terminal one line rewritten in place; into a file or a pipe (CI logs) a line per tenth.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    int lastTenth = -1;
    auto lastShown = started;
    options.progress = [&err, started, terminal, lastTenth, lastShown](int done, int total) mutable {
        const auto now = std::chrono::steady_clock::now();
        const int tenth = total > 0 ? done * 10 / total : 10;
        if (terminal ? (done != total && now - lastShown < std::chrono::milliseconds(200))
                     : tenth == lastTenth)
            return;
        lastShown = now;
        lastTenth = tenth;
        const double s = std::chrono::duration<double>(now - started).count();
        err << (terminal ? "\r" : "") << "experiment: " << done << '/' << total << " runs, "
            << QString::number(s, 'f', 1) << " s" << (terminal && done != total ? "" : "\n") << Qt::flush;
    };
    Experiment experiment(pre, options);
    const ExperimentResult result = experiment.run();
    writeOutputs(ctx, result);

    if (ctx.json()) {
        ctx.writeJson(toJson(result));
        return ExitOk;
    }
    QTextStream &out = ctx.out();
    out << "Experiment on " << ctx.homeName() << " (" << qs(date.toString()) << "): " << result.runs.size()
        << " runs from " << qs(from) << " at " << timeString(options.at) << ", seed " << options.seed << "\n\n";
    printSuccessRates(out, result);
    printTable2(out, result);
    printCensoredAndTiming(out, result);
    out << "\nPre-computation " << QString::number(result.precomputeMs, 'f', 1) << " ms; " << result.plans
        << " plans, mean " << QString::number(result.meanPlanMs, 'f', 2)
        << " ms (paper: 40.51 s and 4.8 s for K = 15, 120 min); " << QString::number(result.seconds, 'f', 1)
        << " s in all\n";
    return ExitOk;
}

} // namespace musb::command
