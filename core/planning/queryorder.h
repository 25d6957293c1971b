#pragma once
// The order in which the studio suggests to look for residents: earliest available first.

#include "model/types.h"

#include <vector>

namespace musb {

class Precomputation;

/// residents (indices) sorted by the first time in [start, deadline) at which they are available
/// (β_p = 1), then by when that available spell ends (the sooner, the more urgent), then by index.
/// Nobody available in the window sorts last.
std::vector<int> earliestAvailableFirst(const Precomputation &pre, std::vector<int> residents,
                                        Seconds start, Seconds deadline);

} // namespace musb
