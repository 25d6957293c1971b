#include "planning/planningcontext.h"

#include "model/validation.h"
#include "planning/learnedbehaviour.h"
#include "planning/planner.h"

#include <algorithm>

namespace musb {

PlanningContext::PlanningContext(Home home, std::shared_ptr<const LearnedBehaviour> learned, std::uint64_t revision)
    : m_home(std::move(home))
    , m_revision(revision)
    , m_given(std::move(learned))
{
    // Learned for other regions (the floor was edited since): plan with uniform L_l instead.
    if (m_given && m_given->covers(m_home))
        m_learned = m_given;
    m_setAside = m_given && !m_learned;
}

PlanningContext::~PlanningContext() = default;

bool PlanningContext::isFor(std::uint64_t revision, const std::shared_ptr<const LearnedBehaviour> &learned) const
{
    return m_revision == revision && m_given == learned;
}

const Issues &PlanningContext::validation() const
{
    if (!m_validation)
        m_validation = std::make_unique<Issues>(validate(m_home));
    return *m_validation;
}

std::shared_ptr<const Precomputation> PlanningContext::precomputation(const Date &date)
{
    const auto hit = std::find_if(m_cache.begin(), m_cache.end(),
                                  [&date](const std::shared_ptr<const Precomputation> &p) { return p->date() == date; });
    if (hit != m_cache.end()) {
        std::rotate(hit, hit + 1, m_cache.end()); // most recently used last
        return m_cache.back();
    }
    auto pre = std::make_shared<const Precomputation>(m_home, date, m_learned.get());
    ++m_builds;
    if (m_cache.size() == kCachedDates)
        m_cache.erase(m_cache.begin());
    m_cache.push_back(pre);
    return pre;
}

} // namespace musb
