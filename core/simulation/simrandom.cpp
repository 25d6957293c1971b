#include "simulation/simrandom.h"

#include <cmath>

namespace musb {

double SimRandom::exponential(double mean)
{
    return -mean * std::log1p(-uniform()); // 1 − u ∈ (0, 1]: never log(0)
}

} // namespace musb
