#pragma once
// π_p(t), the priority of each queried resident on the planner's steps (Eq. 15–16, SPEC §6).

#include "model/types.h"

#include <vector>

namespace musb {

/// Gives resident i of the query a bump over its slice [iH/P, (i+1)H/P) of the window, then scales
/// it (Sinkhorn–Knopp) so that every step with someone available shares exactly 1 among the
/// available residents (Eq. 15) and every resident gets H/P steps of effort where the availabilities
/// allow it, else the least-squares closest totals (Eq. 16). Reuses its buffers across calls.
class PriorityFunction final
{
public:
    static constexpr int kMaxRounds = 1000;
    static constexpr Real kTolerance = 1e-9;

    /// availability: β_p(t_i) as P × H of 0/1; priority is resized to P × H.
    void compute(const Matrix &availability, Matrix &priority);

    /// The row sums Σ_i π_p(t_i) β_p(t_i) aimed at (steps): H/P each where feasible.
    const Vector &rowTargets() const { return m_targets; }
    /// Whether Eq. 16 can hold exactly (every step available to someone, every target H/P).
    bool feasible() const { return m_feasible; }
    int rounds() const { return m_rounds; }

private:
    void groupByMask(const Matrix &availability);
    void solveRowTargets(int steps);
    void snapToLevels();
    void buildPrior(const Matrix &availability);
    void pruneToOptimum();
    void scale();

    int m_residents = 0;
    int m_steps = 0;
    int m_available = 0;                 ///< steps with someone available
    std::vector<unsigned char> m_masks;  ///< distinct availability columns, M × P
    std::vector<int> m_maskCount;        ///< steps per mask
    std::vector<int> m_stepMask;         ///< mask per step, -1 if nobody is available
    Matrix m_share;                      ///< M × P: steps of mask m given to resident p
    Vector m_targets;
    Matrix m_prior;                      ///< P × H
    Vector m_u, m_v, m_rowSums, m_colSums;
    std::vector<std::pair<Real, int>> m_sorted;
    bool m_feasible = true;
    int m_rounds = 0;
};

} // namespace musb
