#include "rendering/analysisplots.h"

#include <QCoreApplication>

#include <algorithm>

namespace musb::doc {

namespace {

QString residentLabel(const Home &home, int resident)
{
    const Resident &r = home.residents[static_cast<size_t>(resident)];
    return QString::fromStdString(r.name.empty() ? r.id : r.name);
}

} // namespace

TimePlot weightsPlot(const Precomputation &pre, int resident, const Query &query, Seconds sampleStep)
{
    // Words in the legend; the formula's names (w_s, w_lkr, w_l, w_env of Eq. 10–11) are in weightSymbol().
    static const char *const kNames[4] = {QT_TRANSLATE_NOOP("musb::doc", "schedule"), QT_TRANSLATE_NOOP("musb::doc", "last seen"),
                                          QT_TRANSLATE_NOOP("musb::doc", "learned"), QT_TRANSLATE_NOOP("musb::doc", "environment")};
    static const QColor kColours[4] = {{0x1f, 0x5f, 0xbf}, {0xd6, 0x27, 0x28}, {0x2c, 0xa0, 0x2c}, {0xe6, 0x7e, 0x22}};
    TimePlot plot;
    plot.setTitle(QCoreApplication::translate("musb::doc", "Weights of the likelihoods for %1 (Eq. 10–11)").arg(residentLabel(pre.home(), resident)));
    plot.setValueLabel(QCoreApplication::translate("musb::doc", "weight"));
    plot.setTimeRange(query.start, query.deadline);
    TimeSeries series[4];
    for (int k = 0; k < 4; ++k) {
        series[k].name = QCoreApplication::translate("musb::doc", kNames[k]);
        series[k].colour = kColours[k];
    }
    series[1].style = Qt::DashLine; // w_s and w_lkr often coincide: keep both visible
    sampleStep = std::max<Seconds>(1, sampleStep);
    for (Seconds t = query.start;; t = std::min(t + sampleStep, query.deadline)) {
        const ResidentLikelihood l = pre.likelihood(resident, t, query.seen);
        for (int k = 0; k < 4; ++k)
            series[k].points.emplace_back(t, l.weights[k]);
        if (t >= query.deadline)
            break;
    }
    for (TimeSeries &s : series)
        plot.addSeries(std::move(s));
    return plot;
}

TimePlot priorityPlot(const Plan &plan, const Home &home)
{
    TimePlot plot;
    plot.setTitle(QCoreApplication::translate("musb::doc", "Priorities of the residents to find (Eq. 15–16); dotted: not available"));
    plot.setValueLabel(QCoreApplication::translate("musb::doc", "priority"));
    plot.setTimeRange(plan.query.start, plan.query.deadline);
    for (int q = 0; q < int(plan.residents.size()) && q < plan.priority.rows(); ++q) {
        TimeSeries s;
        s.name = QStringLiteral("%1. %2").arg(q + 1).arg(residentLabel(home, plan.residents[static_cast<size_t>(q)]));
        s.colour = TimePlot::paletteColour(q);
        s.style = q < 10 ? Qt::SolidLine : Qt::DashLine;
        s.steps = true;
        for (int i = 0; i < plan.priority.cols(); ++i) {
            s.points.emplace_back(plan.query.start + i * plan.dt, plan.priority(q, i));
            s.faint.push_back(i < plan.availability.cols() && plan.availability(q, i) == 0);
        }
        if (plan.priority.cols() > 0)
            s.points.emplace_back(plan.query.deadline, plan.priority(q, plan.priority.cols() - 1));
        plot.addSeries(std::move(s));
    }
    return plot;
}

} // namespace musb::doc
