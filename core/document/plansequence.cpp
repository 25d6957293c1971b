#include "plansequence.h"

#include "document/qtstring.h"

namespace musb::doc {

const char *actionName(ActionKind kind)
{
    switch (kind) {
    case ActionKind::Rest: return "rest";
    case ActionKind::Search: return "search";
    case ActionKind::Drive: return "drive";
    }
    return "rest";
}

QString sequencePlace(const PlanSequence &s, const Home *home, const Floor &floor, bool named)
{
    const auto place = [&](RegionIndex r) {
        const bool hasName = named && home && r >= 0 && r < RegionIndex(home->regions.size())
                             && !home->regions[size_t(r)].name.empty();
        return qs(hasName ? home->regions[size_t(r)].name : floor.regionId(r));
    };
    return s.kind == ActionKind::Drive ? QStringLiteral("→") + place(s.to) : place(s.region);
}

const char *actionName(ActionKind kind, int connector)
{
    return kind == ActionKind::Drive && connector >= 0 ? "ride" : actionName(kind);
}

namespace {

bool continues(const PlanSequence &s, const PlannedAction &a)
{
    if (a.kind != s.kind)
        return false;
    if (a.kind == ActionKind::Rest)
        return a.region == s.region;
    return a.phase > 0 && a.phase == s.steps &&
           (a.kind != ActionKind::Drive || (a.to == s.to && a.connector == s.connector));
}

} // namespace

std::vector<PlanSequence> planSequences(const Plan &plan)
{
    std::vector<PlanSequence> sequences;
    RegionIndex current = plan.from; // a drive's origin: region(α) is already l when T^{d,cross} = 0
    for (const PlannedAction &a : plan.actions) {
        if (sequences.empty() || !continues(sequences.back(), a)) {
            PlanSequence s;
            s.kind = a.kind;
            s.region = a.kind == ActionKind::Drive ? current : a.region;
            s.to = a.to;
            s.firstStep = a.step;
            s.length = a.kind == ActionKind::Rest ? 0 : a.length;
            s.start = a.time;
            s.connector = a.kind == ActionKind::Drive ? a.connector : -1;
            sequences.push_back(s);
            if (a.kind == ActionKind::Drive)
                current = a.to;
        }
        PlanSequence &s = sequences.back();
        ++s.steps;
        if (s.kind == ActionKind::Rest)
            s.length = s.steps;
        s.end = a.time + plan.dt;
        s.reward += a.reward;
    }
    return sequences;
}

std::optional<Seconds> trailingRest(const Plan &plan)
{
    const std::vector<PlanSequence> sequences = planSequences(plan);
    if (sequences.empty() || sequences.back().kind != ActionKind::Rest)
        return std::nullopt;
    const PlanSequence &rest = sequences.back();
    const Seconds length = rest.end - rest.start;
    const Seconds window = plan.query.deadline - plan.query.start;
    if (length < 600 || length * 6 < window)
        return std::nullopt;
    return rest.start;
}

} // namespace musb::doc
