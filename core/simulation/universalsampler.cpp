#include "simulation/universalsampler.h"

#include "simulation/simrandom.h"

#include <cassert>
#include <numeric>

namespace musb {

std::vector<int> UniversalSampler::sample(const std::vector<Real> &weights, int n, SimRandom &random)
{
    assert(n >= 1 && !weights.empty());
    const Real total = std::accumulate(weights.begin(), weights.end(), Real(0));
    assert(total > 0);
    const Real spacing = total / n;
    Real pointer = random.uniform() * spacing;
    std::vector<int> picks;
    picks.reserve(static_cast<size_t>(n));
    Real cumulative = 0;
    size_t i = 0;
    for (int k = 0; k < n; ++k, pointer += spacing) {
        while (i + 1 < weights.size() && cumulative + weights[i] <= pointer) {
            cumulative += weights[i];
            ++i;
        }
        picks.push_back(static_cast<int>(i));
    }
    return picks;
}

} // namespace musb
