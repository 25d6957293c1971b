#include "heatmap.h"

#include "document/planrenderer.h"

#include <QCoreApplication>

#include <algorithm>

namespace musb::ui {

namespace {

QString tr(const char *text) { return QCoreApplication::translate("musb::ui::Heatmap", text); }

const Vector &component(const ResidentLikelihood &l, HeatMode mode)
{
    switch (mode) {
    case HeatMode::Schedule: return l.schedule;
    case HeatMode::LastKnown: return l.lastKnown;
    case HeatMode::Learned: return l.learned;
    case HeatMode::Environment: return l.environment;
    default: return l.combined;
    }
}

int firstQueried(const PreviewSnapshot &s)
{
    return s.query.find.empty() ? 0 : std::max(0, s.pre->home().residentIndex(s.query.find.front()));
}

} // namespace

QString Heatmap::modeName(HeatMode mode)
{
    switch (mode) {
    case HeatMode::Reward: return tr("Search reward");
    case HeatMode::Combined: return tr("Likelihood L (combined)");
    case HeatMode::Schedule: return tr("Schedule L_s");
    case HeatMode::LastKnown: return tr("Last known location L_lkr");
    case HeatMode::Learned: return tr("Learned behaviour L_l");
    case HeatMode::Environment: return tr("Environment prior L_env");
    case HeatMode::Availability: return tr("Available residents");
    }
    return {};
}

bool Heatmap::needsResident(HeatMode mode)
{
    return mode != HeatMode::Reward && mode != HeatMode::Availability;
}

HeatValues Heatmap::evaluate(const PreviewSnapshot &s, HeatMode mode, int resident, Seconds t)
{
    HeatValues heat;
    heat.title = modeName(mode);
    if (!s.pre)
        return heat;
    const Precomputation &pre = *s.pre;
    if (mode == HeatMode::Reward) {
        heat.unit = tr("r(R,t) / A(R), per m²");
        if (!s.plan)
            return heat;
        doc::PlanRenderer renderer; // the exports' own reading of the reward
        renderer.setHome(pre.home(), pre.floor());
        renderer.setPlan(s.plan.get());
        renderer.setTime(t);
        heat.values = renderer.heat();
    } else if (mode == HeatMode::Availability) {
        heat.unit = tr("Σ β·L over the residents to find");
        heat.values.assign(size_t(pre.floor().regionCount()), 0.0);
        for (const std::string &id : s.query.find) {
            const int p = pre.home().residentIndex(id);
            if (p < 0 || pre.isAbsent(p) || pre.availability(p, t) <= 0)
                continue;
            const Vector l = pre.likelihood(p, t, s.query.seen).combined;
            for (Eigen::Index r = 0; r < l.size(); ++r)
                heat.values[size_t(r)] += l(r);
        }
    } else {
        const int p = resident >= 0 && resident < int(pre.home().residents.size()) ? resident : firstQueried(s);
        if (pre.home().residents.empty())
            return heat;
        heat.unit = QString::fromStdString(pre.home().residents[size_t(p)].name) + tr(", probability");
        const ResidentLikelihood likelihood = pre.likelihood(p, t, s.query.seen);
        const Vector &l = component(likelihood, mode);
        heat.values.assign(l.data(), l.data() + l.size());
    }
    for (Real v : heat.values)
        heat.max = std::max(heat.max, v);
    return heat;
}

QHash<QString, QColor> Heatmap::fills(const PreviewSnapshot &s, const HeatValues &heat)
{
    QHash<QString, QColor> out;
    if (!s.pre)
        return out;
    for (size_t r = 0; r < heat.values.size(); ++r)
        out.insert(QString::fromStdString(s.pre->floor().regionId(RegionIndex(r))),
                   doc::PlanRenderer::heatColour(heat.values[r], heat.max));
    return out;
}

} // namespace musb::ui
