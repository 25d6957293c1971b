#pragma once
// The planner's exception: input that does not hold, with one Issue per fault.

#include "model/issue.h"

#include <stdexcept>

namespace musb {

/// Thrown at the edge (a query naming an unknown resident, a deadline before the start, …).
class InputError final : public std::runtime_error
{
public:
    explicit InputError(Issues issues)
        : std::runtime_error(issues.empty() ? "invalid input" : issues.front().message)
        , m_issues(std::move(issues))
    {}
    InputError(std::string feature, std::string message)
        : InputError(Issues{Issue::error(std::move(feature), std::move(message))})
    {}
    const Issues &issues() const { return m_issues; }

private:
    Issues m_issues;
};

} // namespace musb
