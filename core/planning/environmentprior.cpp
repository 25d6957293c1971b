#include "planning/environmentprior.h"

#include "model/floor.h"
#include "planning/likelihoodcombiner.h"

#include <vector>

namespace musb {

EnvironmentPrior::EnvironmentPrior(const Home &home, const Floor &floor)
    : m_values(static_cast<Eigen::Index>(home.residents.size()), floor.regionCount())
    , m_variance(static_cast<Eigen::Index>(home.residents.size()))
{
    for (size_t p = 0; p < home.residents.size(); ++p) {
        const auto row = static_cast<Eigen::Index>(p);
        m_values.row(row) = compute(home, floor, home.residents[p]);
        m_variance[row] = LikelihoodCombiner::variance(m_values.row(row));
    }
}

RowVector EnvironmentPrior::compute(const Home &home, const Floor &floor, const Resident &resident)
{
    const int regions = floor.regionCount();
    const RegionIndex own = floor.indexOf(resident.room);
    // Eq. 7: the home's classes, with the own room taken out of its class as a class of its own
    // (C^p_private); the remaining private rooms stay in C'_private with the class's weight.
    const size_t classes = home.classes.size();
    std::vector<int> members(classes, 0);
    for (RegionIndex r = 0; r < regions; ++r)
        if (r != own && floor.classOf(r) >= 0)
            ++members[static_cast<size_t>(floor.classOf(r))];

    // Eq. 8: normalise over the classes present (at least one region).
    Real total = own >= 0 ? home.ownRoomWeight : 0;
    for (size_t c = 0; c < classes; ++c)
        if (members[c] > 0)
            total += home.classes[c].spareTimeWeight;
    if (!(total > 0))
        return RowVector::Constant(regions, 1.0 / regions);

    RowVector prior(regions);
    for (RegionIndex r = 0; r < regions; ++r) {
        if (r == own) {
            prior[r] = home.ownRoomWeight / total;
            continue;
        }
        const int c = floor.classOf(r); // validated: every region has a class
        prior[r] = c < 0 ? 0
                         : home.classes[static_cast<size_t>(c)].spareTimeWeight / total /
                               members[static_cast<size_t>(c)]; // Eq. 9
    }
    return prior;
}

} // namespace musb
