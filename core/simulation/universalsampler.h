#pragma once
// Stochastic universal sampling (Baker 1987): n picks from a weight vector with n equally spaced
// pointers over the cumulative weights, so each item is picked ⌊n·w⌋ or ⌈n·w⌉ times.

#include "model/types.h"

#include <vector>

namespace musb {

class SimRandom;

/// The sampler the Weighted Informed Walk draws its rooms with (paper §3).
class UniversalSampler final
{
public:
    /// n indices (n ≥ 1; weights ≥ 0 with a positive sum), in pointer order.
    static std::vector<int> sample(const std::vector<Real> &weights, int n, SimRandom &random);
};

} // namespace musb
