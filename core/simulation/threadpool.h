#pragma once
// A minimal std::thread pool for embarrassingly parallel work (the experiment's runs).

#include <functional>

namespace musb {

/// Runs task(worker, item) for every item in [0, count) on `threads` threads (0: all cores),
/// handing items out one at a time in order; worker ∈ [0, threads) identifies the thread so that it
/// can keep state of its own (a Planner). The first exception thrown is rethrown after all joined.
void parallelFor(int count, int threads, const std::function<void(int worker, int item)> &task);

/// The number of threads parallelFor uses for `threads` (0: the hardware's, at least 1).
int effectiveThreads(int threads, int count);

} // namespace musb
