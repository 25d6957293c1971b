#pragma once
// How the studio's benchmarks time: the median of repeated runs, in milliseconds.

#include <QElapsedTimer>

#include <algorithm>
#include <vector>

namespace musb::test {

/// The median of the timings (the upper one of an even count); 0 for none.
inline double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

/// What the timer has measured so far, in milliseconds.
inline double ms(const QElapsedTimer &t)
{
    return static_cast<double>(t.nsecsElapsed()) / 1e6;
}

} // namespace musb::test
