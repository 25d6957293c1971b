#pragma once
// What every plan of one home is made in: the home at a revision, the learned behaviour L_l and
// whether it still covers the floor (by region id), the home's validation, and the day's
// pre-computation, built once per date and kept. The `musb` subcommands, the studio's preview, the
// robot's search session and the simulated robot all plan through one.

#include "model/date.h"
#include "model/home.h"
#include "model/issue.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace musb {

class LearnedBehaviour;
class Precomputation;

/// Not thread-safe: one per thread that plans (the preview's worker has its own).
class PlanningContext final
{
public:
    /// home as it is at revision (a count its owner raises with every edit; 0 for a home that
    /// does not change). learned may be null (uniform L_l).
    explicit PlanningContext(Home home, std::shared_ptr<const LearnedBehaviour> learned = nullptr,
                             std::uint64_t revision = 0);
    ~PlanningContext();
    PlanningContext(const PlanningContext &) = delete;
    PlanningContext &operator=(const PlanningContext &) = delete;

    const Home &home() const { return m_home; }
    std::uint64_t revision() const { return m_revision; }
    /// The L_l the plans use: the one given if it covers this floor's regions (by id), else null.
    const std::shared_ptr<const LearnedBehaviour> &learned() const { return m_learned; }
    /// A learned behaviour was given but is set aside: it was learned for other regions.
    bool learnedSetAside() const { return m_setAside; }
    /// Whether this context is still the one for (home at revision, learned as given).
    bool isFor(std::uint64_t revision, const std::shared_ptr<const LearnedBehaviour> &learned) const;

    /// The home's validation (SPEC §3–§4), made on first use and kept.
    const Issues &validation() const;
    /// The pre-computation of date, made on first use and kept (the last kCachedDates dates).
    /// The home must be valid; throws InputError for a fault the pre-computation finds.
    std::shared_ptr<const Precomputation> precomputation(const Date &date);
    /// How many pre-computations this context has made.
    int builds() const { return m_builds; }

    static constexpr size_t kCachedDates = 3;

private:
    Home m_home;
    std::uint64_t m_revision = 0;
    std::shared_ptr<const LearnedBehaviour> m_given;
    std::shared_ptr<const LearnedBehaviour> m_learned;
    bool m_setAside = false;
    mutable std::unique_ptr<Issues> m_validation;
    std::vector<std::shared_ptr<const Precomputation>> m_cache; ///< most recently used last
    int m_builds = 0;
};

} // namespace musb
