#pragma once
// L_s, the schedule analyzer (Eq. 3), tabulated on the 30 s grid of the whole day.

#include "model/home.h"
#include "model/types.h"

#include <vector>

namespace musb {

class Floor;
class MotionModel;

/// One resident's L_s(p, ·, t) for a date: p_a in an appointment's region while it runs, and
/// between appointments the α-weighted motion-model spread of the neighbouring ones (Eq. 3),
/// tabulated on the analyzer grid with each distinct row stored once.
class ScheduleAnalyzer final
{
public:
    /// An appointment of the date with its region resolved.
    struct Appointment final
    {
        Seconds start = 0;
        Seconds end = 0;
        RegionIndex region = -1;
    };

    /// Uses every item of resident that applies on date (available or not); params gives p_a and
    /// the grid step (analyzerDt).
    ScheduleAnalyzer(const MotionModel &motion, const Floor &floor, const Resident &resident,
                     const Date &date, const Parameters &params);

    int gridSize() const { return static_cast<int>(m_rowOf.size()); }
    /// The latest grid point ≤ t, clamped to the day.
    int gridIndex(Seconds t) const;
    /// L_s(p, ·, t): the row of the latest grid point ≤ t.
    Eigen::Map<const RowVector> at(Seconds t) const;
    /// Var(L_s(p, ·, t)) of Eq. 10, precomputed per grid point.
    Real variance(Seconds t) const { return m_variance[m_rowOf[static_cast<size_t>(gridIndex(t))]]; }

    /// The distinct rows of the grid × E table, in grid order; rowOf(g) picks grid point g's row.
    /// Consecutive grid points mostly share a row (a running appointment; a spread that has
    /// reached the whole floor), so the day takes a few hundred rows instead of 2880.
    const Matrix &values() const { return m_values; }
    int rowOf(int g) const { return m_rowOf[static_cast<size_t>(g)]; }
    const Vector &variances() const { return m_variance; }      ///< per distinct row
    const std::vector<Appointment> &appointments() const { return m_appointments; }

private:
    /// Returns whether the row depends on t only through the reach levels (not on the α weights).
    bool fillBetween(const MotionModel &motion, Seconds t, const Appointment *previous,
                     const Appointment *next, Eigen::Ref<RowVector> out, Eigen::Ref<RowVector> other) const;
    void fillDuring(const Appointment &a, Eigen::Ref<RowVector> out) const;

    Seconds m_step = 30;
    Real m_pA = 0.9;
    Real m_speed = 0.15;
    std::vector<Appointment> m_appointments; ///< sorted by start, non-overlapping (validated)
    Matrix m_values;              ///< distinct rows × E
    Vector m_variance;            ///< per distinct row
    std::vector<int> m_rowOf;     ///< per grid point
};

} // namespace musb
