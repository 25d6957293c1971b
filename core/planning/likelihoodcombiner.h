#pragma once
// Eq. 10–12: the four likelihoods of one resident weighted by how certain each one is.

#include "model/types.h"

#include <array>

namespace musb {

/// Mixes L_s, L_lkr, L_l and L_env by weights proportional to their variances (Eq. 10–12).
class LikelihoodCombiner final
{
public:
    static constexpr int kComponents = 4; ///< s, lkr, l, env — the order of every array here
    using Weights = std::array<Real, kComponents>;

    /// Eq. 10: (1/E) Σ_R (L(R) − 1/E)².
    static Real variance(const Eigen::Ref<const RowVector> &distribution);
    /// Eq. 10 for a distribution uniform over n of E regions (0 elsewhere) — the motion model's shape.
    static Real uniformSubsetVariance(int n, int regionCount);
    /// Eq. 11: w_k = Var_k / Σ Var; equal weights if all variances vanish (SPEC §5).
    static Weights weights(const Weights &variances);
    /// Eq. 12: out = Σ_k w_k L_k.
    static void combine(const Weights &weights, const Eigen::Ref<const RowVector> &schedule,
                        const Eigen::Ref<const RowVector> &lastKnown,
                        const Eigen::Ref<const RowVector> &learned,
                        const Eigen::Ref<const RowVector> &environment, Eigen::Ref<RowVector> out);
};

} // namespace musb
