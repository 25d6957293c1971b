#include "command/experimentdays.h"

#include "rendering/dayschart.h"
#include "simulation/daysexperiment.h"

#include <QJsonArray>

#include <cmath>

namespace musb::command {

namespace {

QJsonObject toJson(const DaysExperimentResult &r)
{
    QJsonArray days;
    for (const DayResult &d : r.days) {
        QJsonArray rows;
        for (const Table2Row &row : d.rows)
            rows.append(QJsonObject{{QStringLiteral("strategy"), qs(row.strategy)},
                                    {QStringLiteral("n"), row.n},
                                    {QStringLiteral("success_rate"), jsonNumber(row.successRate)},
                                    {QStringLiteral("censored_time_min"), jsonNumber(row.censoredTimeMin)},
                                    {QStringLiteral("mean_search_time_min"), jsonNumber(row.meanSearchTimeMin)},
                                    {QStringLiteral("visited_regions"), jsonNumber(row.visitedRegions)}});
        days.append(QJsonObject{{QStringLiteral("date"), qs(d.date.toString())},
                                {QStringLiteral("weekday_table"), d.weekdayTable},
                                {QStringLiteral("sightings_learned"), d.sightings},
                                {QStringLiteral("missed_looks_learned"), d.missedLooks},
                                {QStringLiteral("learn_ms"), d.learnMs},
                                {QStringLiteral("learned_weight"), d.learnedWeight},
                                {QStringLiteral("rows"), rows}});
    }
    QJsonArray strategies;
    for (const std::string &s : r.strategies)
        strategies.append(qs(s));
    return {{QStringLiteral("strategies"), strategies}, {QStringLiteral("days"), days}, {QStringLiteral("seconds"), r.seconds}};
}

void printByDay(QTextStream &out, const DaysExperimentResult &r, const char *title, double Table2Row::*value, int decimals)
{
    for (int n : r.options.grid.ns) {
        out << title << " by day, N = " << n << ":\n  " << QStringLiteral("%1").arg(QStringLiteral("strategy"), -22);
        for (size_t d = 0; d < r.days.size(); ++d)
            out << QStringLiteral("%1").arg(QStringLiteral("d%1").arg(d + 1), 7);
        out << '\n';
        for (const std::string &s : r.strategies) {
            out << "  " << QStringLiteral("%1").arg(qs(s), -22);
            for (const DayResult &d : r.days) {
                const Table2Row *row = d.row(s, n);
                out << QStringLiteral("%1").arg(row ? QString::number(row->*value, 'f', decimals) : QStringLiteral("–"), 7);
            }
            out << '\n';
        }
        out << '\n';
    }
}

} // namespace

int experimentDays(Context &ctx, const Home &home, const Date &date, ExperimentOptions grid)
{
    DaysExperimentOptions options;
    options.first = date;
    options.days = ctx.integer(QStringLiteral("days"), 1, 1);
    options.learners.clear();
    for (const QString &l : ctx.list(QStringLiteral("learn")))
        options.learners.push_back(l.toStdString());
    if (ctx.isSet(QStringLiteral("min-days")))
        options.minDays = ctx.integer(QStringLiteral("min-days"), home.params.learnedMinDays, 1);
    QTextStream &err = ctx.err();
    options.progress = [&err](int done, int total) { err << "experiment: day " << done << '/' << total << '\n' << Qt::flush; };
    grid.progress = nullptr;
    options.grid = std::move(grid);
    const DaysExperimentResult result = runDays(home, options); // InputError: exit 1
    if (ctx.isSet(QStringLiteral("png"))) {
        QString error;
        if (!doc::DaysChart(result).writePng(ctx.value(QStringLiteral("png")), &error))
            throw CommandExit::input(ctx.value(QStringLiteral("png")) + QStringLiteral(": ") + error);
    }
    if (ctx.json()) {
        ctx.writeJson(toJson(result));
        return ExitOk;
    }
    QTextStream &out = ctx.out();
    const SimulationOptions &sim = options.grid.simulation;
    out << "Many days on " << ctx.homeName() << " from " << qs(date.toString()) << ": " << options.days << " days, world "
        << (sim.residents.habits ? "habits" : "paper") << ", " << sim.staffSightings << " staff sightings a run, "
        << options.grid.runs << " runs a cell, seed " << options.grid.seed << "\n\n";
    printByDay(out, result, "Mean success", &Table2Row::successRate, 3);
    printByDay(out, result, "Censored time to find (min)", &Table2Row::censoredTimeMin, 1);
    out << "Nights (sightings and missed looks learned, learning time; w_l, the learned table's weight in L, as the day planned):";
    for (size_t d = 0; d < result.days.size(); ++d) {
        const DayResult &day = result.days[d];
        out << "\n  d" << d + 1 << ' ' << qs(day.date.toString()) << ' ' << qs(std::string(weekdayName(day.date.weekday())))
            << (day.weekdayTable ? " (its weekday's table)" : "") << ": " << day.sightings << " sightings, "
            << day.missedLooks << " missed looks, " << QString::number(day.learnMs, 'f', 1) << " ms; w_l "
            << QString::number(day.learnedWeight, 'f', 4);
    }
    out << "\n\n" << QString::number(result.seconds, 'f', 1) << " s in all\n";
    return ExitOk;
}

} // namespace musb::command
