#pragma once
// What validation's parts share: the wording of numbers, ids and lists in messages, and distances.

#include "model/date.h"
#include "model/geometry.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace musb::validationtext {

inline std::string inQuotes(const std::string &id) { return "\"" + id + "\""; }

inline std::string number(Real x, int decimals = 2)
{
    if (!std::isfinite(x))
        return std::isnan(x) ? "NaN" : (x > 0 ? "infinity" : "-infinity");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

/// A number in its shortest natural form (0.9, 10, 1e-05), for parameter values.
inline std::string plain(Real x)
{
    if (!std::isfinite(x))
        return number(x);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

/// "a", "a and b", "a, b and c".
inline std::string listing(const std::vector<std::string> &items)
{
    std::string text;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0)
            text += i + 1 == items.size() ? " and " : ", ";
        text += items[i];
    }
    return text;
}

inline std::string timeText(Seconds t)
{
    return std::isfinite(t) && t >= 0 ? formatTimeOfDay(t) : number(t, 0) + " s";
}

inline bool finitePoint(const Point &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

inline Real distanceToRing(const Point &p, const std::vector<Point> &ring)
{
    Real best = std::numeric_limits<Real>::infinity();
    for (size_t i = 0; i < ring.size(); ++i)
        best = std::min(best, distanceToSegment(p, ring[i], ring[(i + 1) % ring.size()]));
    return best;
}

} // namespace musb::validationtext
