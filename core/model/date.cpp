#include "model/date.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace musb {

namespace {

bool isLeap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int daysInMonth(int y, int m)
{
    static constexpr std::array<int, 12> days{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return m == 2 && isLeap(y) ? 29 : days[static_cast<size_t>(m - 1)];
}

std::optional<int> parseDigits(std::string_view text)
{
    if (text.empty())
        return std::nullopt;
    for (char c : text)
        if (c < '0' || c > '9')
            return std::nullopt;
    int value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

} // namespace

// Howard Hinnant's days_from_civil / civil_from_days.
long Date::daysSinceEpoch() const
{
    const int y = month <= 2 ? year - 1 : year;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned mp = static_cast<unsigned>(month > 2 ? month - 3 : month + 9);
    const unsigned doy = (153 * mp + 2) / 5 + static_cast<unsigned>(day) - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<long>(doe) - 719468;
}

Date Date::fromDaysSinceEpoch(long z)
{
    z += 719468;
    const long era = (z >= 0 ? z : z - 146096) / 146097;
    const unsigned doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const long y = static_cast<long>(yoe) + era * 400;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    const unsigned d = doy - (153 * mp + 2) / 5 + 1;
    const unsigned m = mp < 10 ? mp + 3 : mp - 9;
    return Date{static_cast<int>(y + (m <= 2)), static_cast<int>(m), static_cast<int>(d)};
}

Weekday Date::weekday() const
{
    // 1970-01-01 was a Thursday.
    const long d = daysSinceEpoch();
    const long idx = ((d % 7) + 7 + 3) % 7; // 0 = Monday
    return static_cast<Weekday>(idx);
}

std::string Date::toString() const
{
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", year, month, day);
    return buf;
}

std::optional<Date> Date::parse(std::string_view text)
{
    if (text.size() != 10 || text[4] != '-' || text[7] != '-')
        return std::nullopt;
    const auto y = parseDigits(text.substr(0, 4));
    const auto m = parseDigits(text.substr(5, 2));
    const auto d = parseDigits(text.substr(8, 2));
    if (!y || !m || !d || *m < 1 || *m > 12 || *d < 1 || *d > daysInMonth(*y, *m))
        return std::nullopt;
    return Date{*y, *m, *d};
}

std::optional<Weekday> parseWeekday(std::string_view text)
{
    for (int i = 0; i < 7; ++i)
        if (weekdayName(static_cast<Weekday>(i)) == text)
            return static_cast<Weekday>(i);
    return std::nullopt;
}

std::string_view weekdayName(Weekday day)
{
    static constexpr std::array<std::string_view, 7> names{"mon", "tue", "wed", "thu",
                                                           "fri", "sat", "sun"};
    return names[static_cast<size_t>(day)];
}

std::optional<double> parseTimeOfDay(std::string_view text)
{
    if (text.size() != 5 && text.size() != 8)
        return std::nullopt;
    if (text[2] != ':' || (text.size() == 8 && text[5] != ':'))
        return std::nullopt;
    const auto h = parseDigits(text.substr(0, 2));
    const auto m = parseDigits(text.substr(3, 2));
    const auto s = text.size() == 8 ? parseDigits(text.substr(6, 2)) : std::optional<int>(0);
    if (!h || !m || !s || *m > 59 || *s > 59 || *h > 24)
        return std::nullopt;
    if (*h == 24 && (*m != 0 || *s != 0))
        return std::nullopt;
    return *h * 3600.0 + *m * 60.0 + *s;
}

std::string formatTimeOfDay(double seconds)
{
    if (!std::isfinite(seconds))
        return "--:--:--";
    // Clamped to 0…100 days: beyond that a count of hours means nothing, and lround overflows.
    long total = std::lround(std::clamp(seconds, 0.0, 100 * 86400.0));
    char buf[32]; // room for any long: no truncation
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
    return buf;
}

} // namespace musb
