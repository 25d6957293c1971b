#pragma once
// L_lkr (Eq. 4): where a resident can be, given the newest detection at or before t.

#include "model/home.h"
#include "model/types.h"

#include <vector>

namespace musb {

class Floor;
class MotionModel;

/// The motion model spread from the resident's newest detection with t_d ≤ t; uniform if none.
class LastKnownLocation final
{
public:
    /// A detection with its region resolved.
    struct Sighting final
    {
        Seconds time = 0;
        RegionIndex region = -1;
    };

    /// sightings of this resident, any order; speed is v_p.
    LastKnownLocation(const MotionModel &motion, Real speed, std::vector<Sighting> sightings);

    /// The detections of residentId among a day's detections; throws InputError naming an unknown
    /// region.
    static std::vector<Sighting> sightingsOf(const std::string &residentId, const std::vector<Detection> &seen,
                                             const Floor &floor);

    /// The newest sighting with time ≤ t (the later one listed on a tie), or nullptr.
    const Sighting *newest(Seconds t) const;
    /// L_lkr(p, ·, t) = p_m(R_d, ·, p, t − t_d) (Eq. 4), uniform when there is no sighting yet.
    void distribution(Seconds t, Eigen::Ref<RowVector> out) const;
    /// out += weight · L_lkr(p, ·, t) in O(|R^r|) (uniform: O(E)).
    void accumulate(Seconds t, Real weight, Eigen::Ref<RowVector> out) const;
    /// Var(L_lkr) of Eq. 10 in closed form: the distribution is uniform over the reach set.
    Real variance(Seconds t) const;

private:
    int reachCount(const Sighting &s, Seconds t) const;

    const MotionModel &m_motion;
    Real m_speed = 0.15;
    std::vector<Sighting> m_sightings; ///< sorted by time, stable
};

} // namespace musb
