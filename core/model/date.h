#pragma once
// A civil date (proleptic Gregorian) with its weekday; schedules recur by weekday or fall on a date.

#include <optional>
#include <string>
#include <string_view>

namespace musb {

enum class Weekday { Mon, Tue, Wed, Thu, Fri, Sat, Sun };

/// A calendar day; the planner works one day at a time (SPEC §2).
struct Date final
{
    int year = 2000;
    int month = 1;
    int day = 1;

    Weekday weekday() const;
    /// Days since 1970-01-01.
    long daysSinceEpoch() const;
    static Date fromDaysSinceEpoch(long days);
    std::string toString() const; ///< "YYYY-MM-DD"
    /// Parses "YYYY-MM-DD"; nullopt for anything else, including 2023-02-30.
    static std::optional<Date> parse(std::string_view text);

    friend auto operator<=>(const Date &, const Date &) = default;
};

std::optional<Weekday> parseWeekday(std::string_view text); ///< "mon" … "sun"
std::string_view weekdayName(Weekday day);                   ///< "mon" … "sun"

/// Parses "HH:MM" or "HH:MM:SS" (00:00 … 24:00:00) into seconds since midnight; nullopt if not.
std::optional<double> parseTimeOfDay(std::string_view text);
/// Formats seconds since midnight as "HH:MM:SS" (rounded to the nearest second).
std::string formatTimeOfDay(double seconds);

} // namespace musb
