#include "simulation/weightedinformedwalk.h"

#include "model/floor.h"
#include "model/home.h"
#include "simulation/simworld.h"
#include "simulation/universalsampler.h"

#include <algorithm>
#include <cctype>

namespace musb {

namespace {

/// The class of the common rooms: id "common", else one whose name mentions "common".
int findCommonClass(const Home &home)
{
    for (size_t c = 0; c < home.classes.size(); ++c)
        if (home.classes[c].id == "common")
            return static_cast<int>(c);
    for (size_t c = 0; c < home.classes.size(); ++c) {
        std::string name = home.classes[c].name;
        std::transform(name.begin(), name.end(), name.begin(),
                       [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        if (name.find("common") != std::string::npos)
            return static_cast<int>(c);
    }
    return -1;
}

} // namespace

WeightedInformedWalk::WeightedInformedWalk(const SimWorld &world, std::uint64_t seed, int noRepeat)
    : m_world(world)
    , m_random(seed)
    , m_noRepeat(noRepeat)
    , m_commonClass(findCommonClass(world.home()))
{}

std::vector<Real> WeightedInformedWalk::weights(const std::vector<int> &remaining) const
{
    const Floor &floor = m_world.floor();
    const size_t n = static_cast<size_t>(floor.regionCount());
    // Class 0: the searched residents' private rooms; 1: common rooms; 2: everything else.
    std::vector<int> group(n, 2);
    for (RegionIndex r = 0; r < floor.regionCount(); ++r)
        if (floor.classOf(r) == m_commonClass)
            group[static_cast<size_t>(r)] = 1;
    for (int resident : remaining) {
        const RegionIndex room = m_world.resident(resident).room;
        if (room >= 0)
            group[static_cast<size_t>(room)] = 0;
    }
    const Real classWeight[3] = {0.5, 0.25, 0.25};
    int count[3] = {0, 0, 0};
    for (int g : group)
        ++count[g];
    Real total = 0;
    for (int g = 0; g < 3; ++g)
        if (count[g] > 0)
            total += classWeight[g];
    std::vector<Real> w(n);
    for (size_t r = 0; r < n; ++r)
        w[r] = classWeight[group[r]] / total / count[group[r]];
    return w;
}

bool WeightedInformedWalk::recentlySearched(RegionIndex r) const
{
    return m_repeatRule && std::find(m_recent.begin(), m_recent.end(), r) != m_recent.end();
}

void WeightedInformedWalk::searched(RegionIndex r)
{
    m_recent.push_back(r);
    while (static_cast<int>(m_recent.size()) > m_noRepeat)
        m_recent.pop_front();
}

void WeightedInformedWalk::refill(const std::vector<int> &remaining)
{
    // One SUS batch of as many picks as there are regions, in random order.
    const std::vector<Real> w = weights(remaining);
    m_batch = UniversalSampler::sample(w, static_cast<int>(w.size()), m_random);
    for (size_t i = m_batch.size(); i > 1; --i)
        std::swap(m_batch[i - 1], m_batch[static_cast<size_t>(m_random.below(static_cast<int>(i)))]);
    m_batchRemaining = remaining;
}

RegionIndex WeightedInformedWalk::pick(const std::vector<int> &remaining, const std::vector<bool> &eligible)
{
    if (remaining != m_batchRemaining)
        m_batch.clear(); // somebody was found: the weights changed
    for (int batches = 0; batches < 4; ++batches) {
        while (!m_batch.empty()) {
            const RegionIndex r = m_batch.back();
            m_batch.pop_back();
            if (eligible[static_cast<size_t>(r)] && !recentlySearched(r))
                return r;
        }
        refill(remaining);
    }
    // Nothing eligible was drawn (a floor almost all barred): any eligible region will do.
    for (RegionIndex r = 0; r < static_cast<RegionIndex>(eligible.size()); ++r)
        if (eligible[static_cast<size_t>(r)] && !recentlySearched(r))
            return r;
    // Fewer eligible regions than the rule needs: the one searched longest ago.
    for (RegionIndex r : m_recent)
        if (eligible[static_cast<size_t>(r)])
            return r;
    return -1;
}

RobotCommand WeightedInformedWalk::next(const RobotView &view)
{
    if (m_target >= 0 && view.region == m_target) {
        m_target = -1;
        searched(view.region);
        return RobotCommand::search();
    }
    const Floor &floor = m_world.floor();
    std::vector<bool> eligible = m_world.navigator().reachable(view.region, view.time);
    for (RegionIndex r = 0; r < floor.regionCount(); ++r)
        if (!floor.robotAllowedAt(r, view.time))
            eligible[static_cast<size_t>(r)] = false;
    m_target = pick(view.remaining, eligible);
    if (m_target < 0)
        return RobotCommand::rest(m_world.home().params.dt);
    if (m_target == view.region) {
        m_target = -1;
        searched(view.region);
        return RobotCommand::search();
    }
    return RobotCommand::goTo(m_target);
}

} // namespace musb
