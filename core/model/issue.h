#pragma once
// A fault or warning about one feature of a home, as validation and planning report them.

#include "model/issuetext.h"

#include <string>
#include <vector>

namespace musb {

/// One message naming the feature (region, doorway, resident, class or member) it is about.
struct Issue final
{
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string feature; ///< feature id, resident id, or a member name such as "musb.parameters.dt"
    std::string message; ///< in English, as `musb` prints it
    IssueText text;      ///< the message's template and values, empty for a message only in English

    static Issue error(std::string feature, std::string message)
    {
        return {Severity::Error, std::move(feature), std::move(message), {}};
    }
    static Issue warning(std::string feature, std::string message)
    {
        return {Severity::Warning, std::move(feature), std::move(message), {}};
    }
    static Issue error(std::string feature, IssueText text)
    {
        std::string message = text.english();
        return {Severity::Error, std::move(feature), std::move(message), std::move(text)};
    }
    static Issue warning(std::string feature, IssueText text)
    {
        std::string message = text.english();
        return {Severity::Warning, std::move(feature), std::move(message), std::move(text)};
    }
    bool isError() const { return severity == Severity::Error; }
};

using Issues = std::vector<Issue>;

inline bool hasErrors(const Issues &issues)
{
    for (const Issue &i : issues)
        if (i.isError())
            return true;
    return false;
}

} // namespace musb
