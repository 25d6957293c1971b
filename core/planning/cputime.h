#pragma once
// The calling thread's CPU time: what a plan costs, however busy the machine (wall time on a
// shared machine counts the other processes' turns too).

#include <ctime>

namespace musb {

/// CPU milliseconds consumed by the calling thread so far (POSIX CLOCK_THREAD_CPUTIME_ID).
inline double threadCpuMilliseconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

} // namespace musb
