#pragma once
// The planner's strings (std::string, UTF-8) as Qt's: one helper for every layer above the planner.

#include <QString>

#include <string>

namespace musb {

/// std::string → QString, UTF-8.
inline QString qs(const std::string &text)
{
    return QString::fromStdString(text);
}

} // namespace musb
