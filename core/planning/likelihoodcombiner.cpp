#include "planning/likelihoodcombiner.h"

namespace musb {

namespace {
/// Below this the variances count as all zero: the weights would be 0/0.
constexpr Real kNoCertainty = 1e-300;
} // namespace

Real LikelihoodCombiner::variance(const Eigen::Ref<const RowVector> &distribution)
{
    const auto n = static_cast<Real>(distribution.size());
    return (distribution.array() - 1.0 / n).square().sum() / n; // Eq. 10
}

Real LikelihoodCombiner::uniformSubsetVariance(int n, int regionCount)
{
    const auto e = static_cast<Real>(regionCount);
    const Real inside = 1.0 / n - 1.0 / e;
    return (n * inside * inside + (e - n) / (e * e)) / e; // Eq. 10, n values 1/n and E − n zeros
}

LikelihoodCombiner::Weights LikelihoodCombiner::weights(const Weights &variances)
{
    Real total = 0;
    for (Real v : variances)
        total += v;
    Weights w;
    for (int k = 0; k < kComponents; ++k)
        w[static_cast<size_t>(k)] = total < kNoCertainty ? 1.0 / kComponents
                                                         : variances[static_cast<size_t>(k)] / total; // Eq. 11
    return w;
}

void LikelihoodCombiner::combine(const Weights &w, const Eigen::Ref<const RowVector> &schedule,
                                 const Eigen::Ref<const RowVector> &lastKnown,
                                 const Eigen::Ref<const RowVector> &learned,
                                 const Eigen::Ref<const RowVector> &environment, Eigen::Ref<RowVector> out)
{
    out.noalias() = w[0] * schedule + w[1] * lastKnown + w[2] * learned + w[3] * environment; // Eq. 12
}

} // namespace musb
