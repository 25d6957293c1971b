#pragma once
// L_env (Eq. 7–9): each resident's spare-time prior over the regions, from the room classes.

#include "model/home.h"
#include "model/types.h"

namespace musb {

class Floor;

/// Per resident, p_C / |regions(C)| over the classes C^p of Eq. 7 (own room split out of the
/// private class), with the class weights normalised over the classes present (Eq. 8–9).
class EnvironmentPrior final
{
public:
    EnvironmentPrior(const Home &home, const Floor &floor);

    /// L_env of Home::residents[resident], constant over the day.
    Eigen::Map<const RowVector> distribution(int resident) const
    {
        return {m_values.row(resident).data(), m_values.cols()};
    }
    Real variance(int resident) const { return m_variance[resident]; }
    const Matrix &values() const { return m_values; } ///< residents × E

    /// Eq. 7–9 for one resident. A room that is not a region counts as absent; if every class
    /// present has weight 0 the prior is uniform.
    static RowVector compute(const Home &home, const Floor &floor, const Resident &resident);

private:
    Matrix m_values;
    Vector m_variance;
};

} // namespace musb
