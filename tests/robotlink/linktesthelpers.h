#pragma once
// What the robot link's tests share: the default home, a fixed date, a free loopback port, a query.

#include "document/homefile.h"
#include "model/date.h"
#include "model/home.h"
#include "planning/planner.h"

#include <QTcpServer>

#include <string>
#include <vector>

namespace musb::test {

inline constexpr Seconds kHour = 3600;

inline Home defaultHome()
{
    doc::LoadResult r = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    if (!r.ok())
        qFatal("the default home does not load");
    return r.document->home;
}

/// The shipped three-floor home, each level with a nav2 map named after it (SPEC §14): what a
/// robot that rides its lifts switches between.
inline Home buildingWithMaps()
{
    doc::LoadResult r = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/three-floors.json"));
    if (!r.ok())
        qFatal("the three-floor home does not load");
    Home home = r.document->home;
    for (Level &level : home.levels)
        level.map = level.id + ".yaml";
    return home;
}

/// The building's day: a Monday.
inline Date buildingDate()
{
    return *Date::parse("2024-03-04");
}

/// r25 lives on the second floor of the three-floor home and is in her room after lunch: a
/// search from the ground floor's hall at 13:30 for 40 min must go upstairs.
inline Query upstairsQuery()
{
    Query q;
    q.find = {"r25"};
    q.start = 13.5 * 3600;
    q.deadline = q.start + 40 * 60;
    q.from = "hall";
    q.date = buildingDate();
    return q;
}

inline Date testDate()
{
    return *Date::parse("2024-03-12"); // a Tuesday
}

inline quint16 freePort()
{
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    return probe.serverPort();
}

/// Find these residents from `at` for `minutes`, starting in the Games Room, on testDate().
inline Query query(std::vector<std::string> find, Seconds at, Seconds minutes)
{
    Query q;
    q.find = std::move(find);
    q.start = at;
    q.deadline = at + minutes * 60;
    q.from = "games";
    q.date = testDate();
    return q;
}

} // namespace musb::test
