#pragma once
// Algorithm 2: finite-horizon backward induction (Eq. 18–19) with the reward R′ = h·R of Eq. 20.

#include "model/types.h"

#include <cstdint>
#include <vector>

namespace musb {

class TransitionSystem;

/// Solves U_t(s) = max_α [R′(α, t) + γ U_{t+1}(succ(α))] backwards from U_H = 0, keeping per (t, s)
/// the policy and, for h, the next `cooldown` search starts and region entries of the plan P*_{t,s}.
/// Buffers are kept across solves and only grown; nothing is allocated inside the t-loop.
class BackwardInduction final
{
public:
    struct Options final
    {
        Real gamma = 0.99;
        int cooldown = 4;    ///< h's window; 0 disables h
        bool hDrives = true; ///< h for drives as well (SPEC §6); false: the literal paper
    };
    /// 0/1 per step (rows) and region (columns): whether the robot may be in the region then.
    using Mask = Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

    explicit BackwardInduction(const TransitionSystem &system);

    /// regionReward: r(R, t_i) = Σ_p π_p β_p L(p, R, t_i) per step (rows, H of them) and region;
    /// R(α, t) = δ(α)·r(region(α), t) (Eq. 17). allowed: H × E, or empty if nothing is ever barred;
    /// a rest, search or drive phase ≥ T^{d,cross} in a barred region is not offered.
    /// closedRides: H × TransitionSystem::rides(), 1 where that lift ride may not start then (its
    /// lift out of service during it), or empty.
    void solve(const Matrix &regionReward, const Mask &allowed, const Options &options,
               const Mask &closedRides = Mask());

    int steps() const { return m_steps; }
    /// U_0(s); −∞ where no sequence of offered actions reaches the horizon.
    Real value(int state) const { return m_value[state]; }
    /// Π_t(s), −1 where every action is a dead end.
    int policy(int t, int state) const { return m_policy(t, state); }
    /// Algorithm 1: the actions from s0 at step 0 to the horizon (value(s0) must be finite).
    void extract(int s0, std::vector<int> &plan) const;
    /// R′(α_t, t) of an extracted plan, h recomputed from the plan's own remainder (which is
    /// P*_{t+1, succ(α_t)}), so Σ γ^t R′_t = U_0(s0).
    void rewards(const std::vector<int> &plan, const Matrix &regionReward, std::vector<Real> &out) const;

private:
    template<bool Masked, bool WithH>
    void run(const Matrix &regionReward, const Mask &allowed, const Mask &closedRides);

    const TransitionSystem &m_system;
    Options m_options;
    int m_steps = 0;
    IntMatrix m_policy;               ///< H × S, grown only
    Vector m_value;                   ///< U_0 after solve
    Vector m_next;                    ///< U_{t+1} while solving
    /// Two layers (t and t+1) of, per state, [#searches, #entries, the regions of the next
    /// `cooldown` search starts, the next `cooldown` regions entered] of P*_{t,s}.
    std::vector<int> m_lists[2];
    std::vector<std::uint64_t> m_listBits[2]; ///< per state: filters of the two lists
    int m_listStride = 2;
};

} // namespace musb
