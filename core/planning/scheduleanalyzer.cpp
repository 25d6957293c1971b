#include "planning/scheduleanalyzer.h"

#include "model/floor.h"
#include "planning/likelihoodcombiner.h"
#include "planning/motionmodel.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace musb {

namespace {
/// Times computed as t0 + i·Δt may land a rounding error below a grid point they mean.
constexpr Real kGridTolerance = 1e-9;

/// What a grid row depends on: an appointment running, or the neighbouring appointments and their
/// reach levels (Mixed: also on the α weights, hence on t itself).
struct RowKey
{
    enum Kind { During, Levels, Mixed } kind = Mixed;
    int previous = -1;
    int next = -1;
    int previousLevel = 0;
    int nextLevel = 0;
    bool operator==(const RowKey &) const = default;
};
} // namespace

ScheduleAnalyzer::ScheduleAnalyzer(const MotionModel &motion, const Floor &floor, const Resident &resident,
                                   const Date &date, const Parameters &params)
    : m_step(params.analyzerDt)
    , m_pA(params.pA)
    , m_speed(resident.speed)
{
    for (const ScheduleItem &item : resident.itemsOn(date)) {
        const RegionIndex r = floor.indexOf(item.region);
        assert(r >= 0 && "validated: appointments lie in existing regions");
        if (r >= 0)
            m_appointments.push_back({item.start, item.end, r});
    }
    const int regions = floor.regionCount();
    const int grid = std::max(1, static_cast<int>(std::ceil(kDaySeconds / m_step - kGridTolerance)));
    m_rowOf.resize(static_cast<size_t>(grid));
    std::vector<Real> rows; // distinct rows, row-major
    RowVector row(regions);
    RowVector scratch(regions);

    // One sweep: `next` is the first appointment starting after t, `previous` the one before it.
    // A row that depends on t only through its reach levels (during an appointment, one-sided, or
    // both spreads saturated and equal) is the same as the last one when its key is: skip it.
    const int saturated = motion.levelCount();
    RowKey last;
    bool lastReusable = false;
    size_t next = 0;
    for (int g = 0; g < grid; ++g) {
        const Seconds t = g * m_step;
        while (next < m_appointments.size() && m_appointments[next].start <= t)
            ++next;
        const Appointment *previous = next > 0 ? &m_appointments[next - 1] : nullptr;
        const Appointment *following = next < m_appointments.size() ? &m_appointments[next] : nullptr;
        RowKey key;
        if (previous && t < previous->end) {
            key = {RowKey::During, static_cast<int>(next) - 1, -1, 0, 0};
        } else {
            key.previous = previous ? static_cast<int>(next) - 1 : -1;
            key.next = following ? static_cast<int>(next) : -1;
            key.previousLevel = previous ? motion.level(m_speed * (t - previous->end)) : 0;
            key.nextLevel = following ? motion.level(m_speed * (following->start - t)) : 0;
            const bool both = previous && following;
            key.kind = !both || (key.previousLevel == saturated && key.nextLevel == saturated) ? RowKey::Levels
                                                                                                : RowKey::Mixed;
        }
        if (g > 0 && lastReusable && key == last) {
            m_rowOf[static_cast<size_t>(g)] = m_rowOf[static_cast<size_t>(g) - 1];
            continue;
        }
        bool reusable = key.kind != RowKey::Mixed;
        if (key.kind == RowKey::During)
            fillDuring(*previous, row);
        else
            reusable = fillBetween(motion, t, previous, following, row, scratch) && reusable;
        last = key;
        lastReusable = reusable;
        const bool repeat = !rows.empty() && std::equal(row.data(), row.data() + regions, rows.end() - regions);
        if (!repeat)
            rows.insert(rows.end(), row.data(), row.data() + regions);
        m_rowOf[static_cast<size_t>(g)] = static_cast<int>(rows.size() / static_cast<size_t>(regions)) - 1;
    }
    const auto distinct = static_cast<Eigen::Index>(rows.size() / static_cast<size_t>(regions));
    m_values = Eigen::Map<const Matrix>(rows.data(), distinct, regions);
    m_variance.resize(distinct);
    for (Eigen::Index r = 0; r < distinct; ++r)
        m_variance[r] = LikelihoodCombiner::variance(m_values.row(r));
}

int ScheduleAnalyzer::gridIndex(Seconds t) const
{
    const auto g = static_cast<int>(std::floor(t / m_step + kGridTolerance));
    return std::clamp(g, 0, gridSize() - 1);
}

Eigen::Map<const RowVector> ScheduleAnalyzer::at(Seconds t) const
{
    return {m_values.row(m_rowOf[static_cast<size_t>(gridIndex(t))]).data(), m_values.cols()};
}

void ScheduleAnalyzer::fillDuring(const Appointment &a, Eigen::Ref<RowVector> out) const
{
    const auto regions = out.size();
    if (regions == 1) {
        out[0] = 1;
        return;
    }
    out.setConstant((1 - m_pA) / static_cast<Real>(regions - 1));
    out[a.region] = m_pA;
}

bool ScheduleAnalyzer::fillBetween(const MotionModel &motion, Seconds t, const Appointment *previous,
                                   const Appointment *next, Eigen::Ref<RowVector> out,
                                   Eigen::Ref<RowVector> other) const
{
    if (!previous && !next) {
        out.setConstant(1.0 / static_cast<Real>(out.size()));
        return true;
    }
    // Eq. 3 with t_{k−1} = end of the previous appointment and t_{k+1} = start of the next one;
    // a missing neighbour gets weight 0 and the other one weight 1 (the paper's rule).
    Real alphaPrevious = previous ? 1 : 0;
    Real alphaNext = next ? 1 : 0;
    if (previous && next) {
        const Seconds span = next->start - previous->end;
        alphaPrevious = (next->start - t) / span;
        alphaNext = (t - previous->end) / span;
    }
    out.setZero();
    const Real radiusPrevious = previous ? m_speed * (t - previous->end) : 0;
    const Real radiusNext = next ? m_speed * (next->start - t) : 0;
    // Once both spreads cover their whole component they no longer depend on t; if they are then
    // the same distribution, Eq. 3 gives it exactly (α_{k−1} + α_{k+1} = 1) — and the row repeats.
    const int saturated = motion.levelCount();
    if (previous && next && motion.level(radiusPrevious) == saturated && motion.level(radiusNext) == saturated) {
        other.setZero();
        motion.addPropagatedAppointment(previous->region, m_pA, radiusPrevious, 1, out);
        motion.addPropagatedAppointment(next->region, m_pA, radiusNext, 1, other);
        if (out == other)
            return true;
        out.setZero();
    }
    if (previous)
        motion.addPropagatedAppointment(previous->region, m_pA, radiusPrevious, alphaPrevious, out);
    if (next)
        motion.addPropagatedAppointment(next->region, m_pA, radiusNext, alphaNext, out);
    return !(previous && next);
}

} // namespace musb
