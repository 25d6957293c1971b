#pragma once
// A fault or warning about one feature of a home, as validation and planning report them.

#include <string>
#include <vector>

namespace musb {

/// One message naming the feature (region, doorway, resident, class or member) it is about.
struct Issue final
{
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    std::string feature; ///< feature id, resident id, or a member name such as "musb.parameters.dt"
    std::string message;

    static Issue error(std::string feature, std::string message)
    {
        return {Severity::Error, std::move(feature), std::move(message)};
    }
    static Issue warning(std::string feature, std::string message)
    {
        return {Severity::Warning, std::move(feature), std::move(message)};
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
