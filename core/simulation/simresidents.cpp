#include "simulation/simresidents.h"

#include "model/floor.h"
#include "model/geometry.h"
#include "model/home.h"
#include "simulation/simrandom.h"
#include "simulation/simworld.h"

#include <algorithm>

namespace musb {

namespace {

constexpr Seconds kTimeEpsilon = 1e-9;

} // namespace

SimResidents::SimResidents(const SimWorld &world, const ResidentBehaviour &behaviour, std::uint64_t seed)
    : m_world(&world)
{
    const int n = world.residentCount();
    m_agents.reserve(static_cast<size_t>(n));
    // Each resident has its own stream, so residents live the same day whatever the robot does.
    for (int i = 0; i < n; ++i) {
        m_agents.emplace_back(world, i, behaviour, mixSeed(seed, 1000 + static_cast<std::uint64_t>(i)));
        m_present.push_back(!world.resident(i).absent);
    }
    m_sighting.assign(static_cast<size_t>(n), -1);
    m_queried.assign(static_cast<size_t>(n), false);
    m_found.assign(static_cast<size_t>(n), false);
}

void SimResidents::warmUp(Seconds t, Seconds warmup, Seconds tick)
{
    warmUp(t, warmup, tick, {}, {});
}

void SimResidents::warmUp(Seconds t, Seconds warmup, Seconds tick, const std::vector<Seconds> &stops,
                          const std::function<void(size_t)> &seen)
{
    const Seconds warmStart = std::max(0.0, t - warmup);
    for (ResidentAgent &r : m_agents)
        if (m_present[static_cast<size_t>(r.index())])
            r.start(warmStart);
    size_t stop = 0;
    for (long k = 0;; ++k) {
        const Seconds s = warmStart + static_cast<double>(k) * tick;
        for (; stop < stops.size() && stops[stop] <= s + kTimeEpsilon; ++stop)
            seen(stop);
        if (s >= t - kTimeEpsilon)
            break;
        update(s, std::min(tick, t - s));
    }
}

void SimResidents::update(Seconds t, Seconds dt)
{
    for (ResidentAgent &r : m_agents)
        if (m_present[static_cast<size_t>(r.index())])
            r.update(t, dt);
}

const std::vector<SimSighting> &SimResidents::sense(const Point &p, Seconds t, int level)
{
    const Floor &floor = m_world->floor();
    const Real range = m_world->home().params.sensingRange;
    m_inView.clear();
    for (const ResidentAgent &agent : m_agents) {
        const size_t i = static_cast<size_t>(agent.index());
        if (!m_present[i])
            continue;
        const bool sameLevel = level >= 0 && !agent.inTransit() && floor.level(agent.region()) == level;
        if (!sameLevel || distance(p, agent.position()) > range || !floor.insideFloor(p, agent.position(), level)) {
            m_sighting[i] = -1;
            continue;
        }
        const bool fresh = m_sighting[i] != agent.region();
        m_sighting[i] = agent.region();
        m_inView.push_back({agent.index(), agent.region(), fresh, agent.available(t)});
    }
    return m_inView;
}

void SimResidents::setQueried(const std::vector<int> &residents)
{
    std::fill(m_queried.begin(), m_queried.end(), false);
    for (int r : residents)
        m_queried[static_cast<size_t>(r)] = true;
}

bool SimResidents::find(const SimSighting &s)
{
    const size_t i = static_cast<size_t>(s.resident);
    if (!m_queried[i] || m_found[i] || !s.available)
        return false;
    m_found[i] = true;
    return true;
}

} // namespace musb
