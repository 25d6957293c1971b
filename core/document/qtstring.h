#pragma once
// The planner's strings (std::string, UTF-8) as Qt's: one helper for every layer above the planner.

#include <QString>

#include <string>
#include <string_view>

namespace musb {

/// std::string → QString, UTF-8.
inline QString qs(const std::string &text)
{
    return QString::fromStdString(text);
}

/// std::string_view → QString, UTF-8.
inline QString qs(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

} // namespace musb
