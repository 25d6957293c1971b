#include "planning/lastknownlocation.h"

#include "model/floor.h"
#include "planning/likelihoodcombiner.h"
#include "planning/motionmodel.h"
#include "model/residentdetections.h"

#include <algorithm>

namespace musb {

LastKnownLocation::LastKnownLocation(const MotionModel &motion, Real speed, std::vector<Sighting> sightings)
    : m_motion(motion)
    , m_speed(speed)
    , m_sightings(std::move(sightings))
{
    std::stable_sort(m_sightings.begin(), m_sightings.end(),
                     [](const Sighting &x, const Sighting &y) { return x.time < y.time; });
}

std::vector<LastKnownLocation::Sighting> LastKnownLocation::sightingsOf(const std::string &residentId,
                                                                        const std::vector<Detection> &seen,
                                                                        const Floor &floor)
{
    return residentDetections<Sighting>(residentId, seen, floor);
}

const LastKnownLocation::Sighting *LastKnownLocation::newest(Seconds t) const
{
    const auto it = std::upper_bound(m_sightings.begin(), m_sightings.end(), t,
                                     [](Seconds time, const Sighting &s) { return time < s.time; });
    return it == m_sightings.begin() ? nullptr : &*(it - 1);
}

int LastKnownLocation::reachCount(const Sighting &s, Seconds t) const
{
    return m_motion.reachCount(s.region, m_speed * (t - s.time));
}

void LastKnownLocation::distribution(Seconds t, Eigen::Ref<RowVector> out) const
{
    if (const Sighting *s = newest(t))
        m_motion.row(s->region, m_speed * (t - s->time), out); // Eq. 4
    else
        out.setConstant(1.0 / static_cast<Real>(out.size()));
}

void LastKnownLocation::accumulate(Seconds t, Real weight, Eigen::Ref<RowVector> out) const
{
    const Sighting *s = newest(t);
    if (!s) {
        out.array() += weight / static_cast<Real>(out.size());
        return;
    }
    const auto members = m_motion.reach(s->region, m_speed * (t - s->time));
    const Real share = weight / static_cast<Real>(members.size());
    for (RegionIndex r : members)
        out[r] += share;
}

Real LastKnownLocation::variance(Seconds t) const
{
    const int regions = m_motion.regionCount();
    const Sighting *s = newest(t);
    return LikelihoodCombiner::uniformSubsetVariance(s ? reachCount(*s, t) : regions, regions);
}

} // namespace musb
