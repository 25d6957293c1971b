#include "heatmap.h"

#include "rendering/planrenderer.h"
#include "planning/planstep.h"

#include <QCoreApplication>

#include <algorithm>

namespace musb::ui {

namespace {

QString tr(const char *text) { return QCoreApplication::translate("musb::ui::Heatmap", text); }

/// The likelihood a mode shows (Combined for the modes that show none alone).
LikelihoodComponent componentOf(HeatMode mode)
{
    switch (mode) {
    case HeatMode::Schedule: return LikelihoodComponent::Schedule;
    case HeatMode::LastKnown: return LikelihoodComponent::LastKnown;
    case HeatMode::Learned: return LikelihoodComponent::Learned;
    case HeatMode::Environment: return LikelihoodComponent::Environment;
    default: return LikelihoodComponent::Combined;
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
    case HeatMode::Combined: return tr("Where the resident is likely to be");
    case HeatMode::Schedule: return tr("From the schedule alone");
    case HeatMode::LastKnown: return tr("From where they were last seen");
    case HeatMode::Learned: return tr("From learned habits");
    case HeatMode::Environment: return tr("From the kinds of rooms");
    case HeatMode::Availability: return tr("Where residents can be found now");
    }
    return {};
}

QString Heatmap::modeDetail(HeatMode mode)
{
    switch (mode) {
    case HeatMode::Reward: return tr("What the robot earns by searching each room now, per m² (Eq. 17)");
    case HeatMode::Combined: return tr("All four sources combined, weighted by how sure each is (L, Eq. 12)");
    case HeatMode::Schedule: return tr("Appointments and the walks between them (L_s, Eq. 3)");
    case HeatMode::LastKnown: return tr("Spreading out from the last sighting (L_lkr, Eq. 4)");
    case HeatMode::Learned: return tr("Where the resident was found on earlier days at this time (L_l, Eq. 5–6)");
    case HeatMode::Environment: return tr("Spare time by room class, own room first (L_env, Eq. 7–9)");
    case HeatMode::Availability: return tr("The residents to find who may be disturbed now, added up");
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
    heat.mode = mode;
    if (!s.pre)
        return heat;
    const Precomputation &pre = *s.pre;
    if (mode == HeatMode::Reward) {
        heat.unit = tr("r(R,t) / A(R), per m²");
        if (!s.plan)
            return heat;
        heat.values = rewardPerSquareMetre(*s.plan, planStep(*s.plan, t), pre.floor()); // as the exports
    } else if (mode == HeatMode::Availability) {
        heat.unit = tr("likelihood, added over the residents who may be disturbed");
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
        const Resident &r = pre.home().residents[size_t(p)];
        heat.title = tr("%1: %2").arg(QString::fromStdString(r.name.empty() ? r.id : r.name), modeName(mode));
        heat.unit = tr("probability of being in each room");
        const ResidentLikelihood likelihood = pre.likelihood(p, t, s.query.seen);
        const Vector &l = likelihood.component(componentOf(mode));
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
