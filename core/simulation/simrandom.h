#pragma once
// Seeded random numbers for the simulator: the same stream on every platform and standard library.

#include <cstdint>
#include <random>

namespace musb {

/// splitmix64's finaliser: mixes value into seed, so that (seed, n, deadline, run) give independent
/// streams whatever the order in which they are asked for.
constexpr std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t value)
{
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (value + 1);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// A Mersenne Twister with hand-written distributions (the std ones differ between libraries).
class SimRandom final
{
public:
    explicit SimRandom(std::uint64_t seed) : m_engine(seed) {}

    std::uint64_t bits() { return m_engine(); }
    /// Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform in {0, …, n − 1}; n > 0.
    int below(int n)
    {
        const int k = static_cast<int>(uniform() * n);
        return k < n ? k : n - 1;
    }
    bool chance(double p) { return uniform() < p; }
    /// Exponentially distributed with the given mean (inverse transform).
    double exponential(double mean);

private:
    std::mt19937_64 m_engine;
};

} // namespace musb
