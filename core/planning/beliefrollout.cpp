// musb-belief's rollouts: the belief at a step, the searches and waits on offer, applying one.

#include "planning/beliefplannerdetail.h"

#include "model/floor.h"

#include <algorithm>
#include <cmath>

namespace musb {

namespace {

using detail::kWait;
using detail::slotOf;

/// The robot's stop with a resident it found (SPEC §7's minute of interaction). Counting it in
/// the rollouts found −0.02 to +0.24 points more per N and home (forty seeds, paired); an earlier
/// stop, before the waits for an appointment's beginning, had found no gain.
constexpr Seconds kTalk = 60;
constexpr Real kNegligible = 1e-12;
constexpr Seconds kLongestWait = 1200;  ///< a wait for an appointment's end starts at most this early

} // namespace

void BeliefPlanner::Impl::snapshot(const State &s, Seconds t)
{
    std::fill(factorNow.begin(), factorNow.end(), 1.0);
    for (RegionIndex r : s.looks.looked()) {
        factorNow[static_cast<size_t>(r)] = s.looks.factor(r, t);
        lookNow[static_cast<size_t>(r)] = s.looks.lastLook(r);
    }
    for (size_t i = 0; i < targets.size(); ++i) {
        const Target &target = targets[i];
        const Real *row = availableRow(target, t);
        Real lost = 0;
        for (RegionIndex r : s.looks.looked())
            lost += row[r] * (1 - lookFactorNow(target, r, row));
        Snapshot &out = snap[i];
        out.norm = std::max(1e-12, 1 - lost);
        out.dwellMass = 0;
        out.others = 1;
        if (target.dwellRegion < 0 || t >= target.dwellEnd)
            continue;
        const RegionIndex d = target.dwellRegion;
        Real mass = std::exp(-(t - target.dwellTime) / tau);
        if (s.looks.lastLook(d) > target.dwellTime)
            mass *= factorNow[static_cast<size_t>(d)]; // looked there since the sighting, in vain
        const Real corrected = row[d] * lookFactorNow(target, d, row) / out.norm;
        if (mass > corrected && corrected < 1) {
            out.dwellMass = mass;
            out.others = (1 - mass) / (1 - corrected);
        }
    }
}

Real BeliefPlanner::Impl::belief(size_t target, RegionIndex r, Seconds t, Real factor, Seconds lookTime,
                                 bool waitedFor) const
{
    const Target &tg = targets[target];
    const Snapshot &s = snap[target];
    if (r == tg.dwellRegion && s.dwellMass > 0)
        return s.dwellMass;
    const Real *row = waitedFor ? priorRow(tg, tg.held) : availableRow(tg, t);
    return row[r] * lookFactor(tg, r, factor, lookTime, row) / s.norm * s.others;
}

void BeliefPlanner::Impl::choices(const State &s, std::vector<Choice> &out)
{
    // The hot loop of every rollout: the looks' factors and the discount are taken at the step's
    // time (a drive is short against τ), the prior and the weights at the arrival's slot.
    out.clear();
    snapshot(s, s.time); // fills factorNow
    const Real discountNow = discount(s.time);
    for (RegionIndex r = 0; r < regions; ++r) {
        const Seconds drive = driveTime(s.at, r);
        if (!std::isfinite(drive))
            continue;
        Choice c;
        c.region = r;
        c.arrive = s.time + drive;
        if (!searchWindow(c, c.arrive))
            continue;
        const long g = slotOf(c.arrive);
        const long wg = std::clamp(g - firstSlot, 0L, slotCount - 1);
        Real gain = 0;
        for (size_t i = 0; i < targets.size(); ++i) {
            const Target &t = targets[i];
            const Real w = t.weight[static_cast<size_t>(wg)];
            if (w == 0)
                continue;
            const Snapshot &sn = snap[i];
            Real b;
            if (r == t.dwellRegion && sn.dwellMass > 0) {
                b = sn.dwellMass;
            } else {
                const Real *row = t.rows[static_cast<size_t>(wg)];
                b = row[r] * lookFactorNow(t, r, row) / sn.norm * sn.others;
            }
            gain += w * s.unfound[i] * b;
        }
        offer(c, gain, s, discountNow, out);
    }
    waitChoices(s, discountNow, out);
}

bool BeliefPlanner::Impl::searchWindow(Choice &c, Seconds entered) const
{
    // The search from c.arrive, cut at the deadline; the robot in c.region from `entered` on.
    if (c.arrive >= planDeadline)
        return false;
    const RegionIndex r = c.region;
    const Seconds length = searchLength(r);
    c.end = std::min(planDeadline, c.arrive + length);
    c.share = length > 0 ? (c.end - c.arrive) / length : 1;
    // SPEC §13: never a look at a barred region
    return !restricted[static_cast<size_t>(r)]
        || (floor.robotAllowedAt(r, entered) && floor.robotAllowedAt(r, c.end - 1e-6));
}

void BeliefPlanner::Impl::offer(Choice &c, Real gain, const State &s, Real discountNow, std::vector<Choice> &out) const
{
    // Σ_p w_p S_p b_p(R) → the search's discounted chance to find, per second from now.
    const Real finds = s.looks.fresh(c.region, c.arrive, q * c.share, LookMemory::Look::Sweep);
    gain *= finds * discountNow * discountAfter((c.arrive + c.end) / 2 - s.time);
    c.index = gain / std::max(1e-6, c.end - s.time);
    if (c.index > kNegligible)
        out.push_back(c);
}

void BeliefPlanner::Impl::waitChoices(const State &s, Real discountNow, std::vector<Choice> &out) const
{
    // A wait for resident i outside r, entering it at `arrive`, for her appointment (not to be
    // disturbed) that ends or begins at `event`; held: her belief is taken just before the end,
    // where the appointment holds her. The others' beliefs are taken at the search.
    const auto offerWait = [&](size_t i, RegionIndex r, Seconds event, Seconds arrive, bool held) {
        if (event <= s.time || event >= planDeadline || event - s.time > kLongestWait || s.unfound[i] <= 0)
            return;
        const Seconds drive = driveTime(s.at, r);
        if (!std::isfinite(drive) || s.time + drive > arrive)
            return; // too late to wait: an ordinary search there covers it
        Choice c;
        c.region = r;
        c.arrive = arrive;
        c.waitFor = static_cast<int>(i);
        c.held = held;
        if (!searchWindow(c, s.time + drive))
            return;
        const Real factor = factorNow[static_cast<size_t>(r)];
        const Seconds looked = lookNow[static_cast<size_t>(r)];
        Real gain = 0;
        for (size_t j = 0; j < targets.size(); ++j)
            gain += weight(targets[j], c.arrive) * s.unfound[j] * belief(j, r, c.arrive, factor, looked, held && j == i);
        offer(c, gain, s, discountNow, out);
    };
    // Where a wanted resident's appointment ends: meet her as she becomes available.
    for (size_t i = 0; i < targets.size(); ++i)
        offerWait(i, targets[i].riseRegion, targets[i].rise, targets[i].rise, true);
    // Where one begins: the residents come a little early, and the search there is done by then.
    for (size_t i = 0; i < targets.size(); ++i)
        if (const Target &t = targets[i]; t.fallRegion >= 0)
            offerWait(i, t.fallRegion, t.fall, t.fall - searchLength(t.fallRegion), false);
}

std::vector<RegionIndex> BeliefPlanner::Impl::route(RegionIndex a, RegionIndex b) const
{
    std::vector<RegionIndex> path{a};
    while (a != b && a >= 0) {
        a = next(a, b);
        path.push_back(a);
    }
    return path;
}

void BeliefPlanner::Impl::apply(State &s, const Choice &c)
{
    // Passes on the way (their chance to meet p, their negative information), then the search.
    snapshot(s, s.time);
    const std::vector<RegionIndex> path = route(s.at, c.region);
    Real finds = 0; // the step's expected finds
    const auto find = [&](RegionIndex r, Seconds t, Real strength, LookMemory::Look kind) {
        const Real factor = s.looks.factor(r, t);
        const Real fresh = s.looks.fresh(r, t, strength, kind);
        Real gain = 0;
        for (size_t i = 0; i < targets.size(); ++i) {
            const bool waited = c.held && static_cast<int>(i) == c.waitFor && r == c.region;
            const Real p = fresh * belief(i, r, t, factor, s.looks.lastLook(r), waited);
            const Real w = weight(targets[i], t);
            gain += w * s.unfound[i] * p;
            if (w > 0) {
                finds += s.unfound[i] * p;
                s.unfound[i] *= 1 - p;
            }
        }
        s.looks.look(r, t, strength, kind);
        return gain;
    };
    Real passed = 0;
    for (size_t h = 1; h + 1 < path.size(); ++h) {
        const RegionIndex r = path[h];
        const Seconds t = s.time + driveTime(s.at, r);
        const Real seen = std::min(1.0, passCoverage(path[h - 1], r, false) + passCoverage(r, path[h + 1], true));
        passed += find(r, t, q * seen, LookMemory::Look::Pass) * discount(t);
    }
    BeliefStep step;
    step.kind = BeliefStep::Kind::Search;
    step.region = c.region;
    step.start = s.time;
    step.arrive = c.arrive;
    step.end = c.end;
    step.waits = c.waitFor >= 0;
    step.gain = find(c.region, c.arrive, q * c.share, LookMemory::Look::Sweep) + passed;
    s.value += step.gain * discount((c.arrive + c.end) / 2);
    // Every find costs the robot the minute of talk with her (SPEC §7) before it goes on, in
    // expectation. Not in the whole-window Plan: its steps run back to back, and a find there
    // ends it (the robot replans).
    s.time = c.end + (stepTimed ? 0 : kTalk * finds);
    s.at = c.region;
    step.unfound = unfound(s);
    s.steps.push_back(step);
}

Real BeliefPlanner::Impl::unfound(const State &s) const
{
    const long g = std::clamp(slotOf(s.time) - firstSlot, 0L, slotCount - 1);
    Real left = 0;
    for (size_t i = 0; i < targets.size(); ++i)
        left += s.unfound[i] * targets[i].later[static_cast<size_t>(g)];
    return left;
}

Real BeliefPlanner::Impl::passCoverage(RegionIndex k, RegionIndex l, bool fromSide) const
{
    const std::vector<DrivePath> &drives = floor.drives(k);
    for (size_t i = 0; i < drives.size(); ++i)
        if (drives[i].to == l)
            return fromSide ? coverage[static_cast<size_t>(k)][i].first : coverage[static_cast<size_t>(k)][i].second;
    return 0;
}

void BeliefPlanner::Impl::wait(State &s, Seconds until) const
{
    BeliefStep step;
    step.kind = BeliefStep::Kind::Wait;
    step.region = s.at;
    step.route = {s.at};
    step.start = s.time;
    step.arrive = step.end = until;
    s.time = until;
    step.unfound = unfound(s);
    s.steps.push_back(step);
}

void BeliefPlanner::Impl::rollout(State &s, Seconds until, int steps)
{
    until = std::min(until, planDeadline);
    for (int k = 0; k < steps && s.time < until - 1e-6; ++k) {
        choices(s, scratch);
        if (scratch.empty()) {
            wait(s, std::min(until, s.time + kWait));
            continue;
        }
        const auto best = std::max_element(scratch.begin(), scratch.end(),
                                           [](const Choice &a, const Choice &b) { return a.index < b.index; });
        apply(s, *best);
    }
}

} // namespace musb
