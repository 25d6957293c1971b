#include "model/levelchecks.h"

#include "model/validationtext.h"

#include <set>

namespace musb::levelchecks {

using namespace validationtext;

namespace {

constexpr Real kStopDoorTolerance = 0.5; ///< SPEC §14: a stop's door within 0.5 m of its region

/// True if p lies inside the polygon with these open corners (even-odd rule).
bool inside(const Point &p, const std::vector<Point> &ring)
{
    bool in = false;
    for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Point &a = ring[i], &b = ring[j];
        if ((a.y() > p.y()) != (b.y() > p.y())
            && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

namespace arg = issuearg;

IssueText say(const char *source, std::vector<IssueArg> args = {}) { return {source, std::move(args)}; }

/// A level by id, in quotes (the studio shows its name).
IssueArg levelArg(const Home &home, const std::string &level)
{
    return arg::quoted(level.empty() ? home.firstLevelId() : level);
}

IssueArg connectorName(const Connector &c)
{
    return arg::text(c.isLift() ? say(QT_TRANSLATE_NOOP("Issue", "Lift %1"), {arg::quoted(c.id)})
                                : say(QT_TRANSLATE_NOOP("Issue", "Stairs %1"), {arg::quoted(c.id)}));
}

class ConnectorChecker final
{
public:
    ConnectorChecker(const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                     const std::vector<std::vector<Point>> &rings, Issues &issues)
        : m_home(home), m_regionIndex(regionIndex), m_rings(rings), m_issues(issues)
    {}

    void check(const Connector &c)
    {
        const IssueArg name = connectorName(c);
        const IssueArg stops = arg::count(c.stops.size());
        if (c.isLift() && c.stops.size() < 2)
            error(c.id, c.stops.size() == 1 ? say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 stop; a lift needs at least two."), {name, stops})
                                            : say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 stops; a lift needs at least two."), {name, stops}));
        if (!c.isLift() && c.stops.size() != 2)
            error(c.id, c.stops.size() == 1
                            ? say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 stop; a staircase has exactly two."), {name, stops})
                            : say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 stops; a staircase has exactly two."), {name, stops}));
        std::set<int> levels;
        for (size_t i = 0; i < c.stops.size(); ++i) {
            const int level = m_home.levelIndex(c.stops[i].level);
            if (level >= 0 && !levels.insert(level).second)
                error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has two stops on level %2; it has at most one stop per level."),
                                {name, levelArg(m_home, c.stops[i].level)}));
            stop(c, i, level);
        }
        times(c);
    }

private:
    void error(const std::string &feature, IssueText text) { m_issues.push_back(Issue::error(feature, std::move(text))); }

    void stop(const Connector &c, size_t i, int level)
    {
        const ConnectorStop &s = c.stops[i];
        const IssueArg name = arg::text(say(QT_TRANSLATE_NOOP("Issue", "%1's stop %2"), {connectorName(c), arg::count(i + 1)}));
        if (level < 0) {
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is on the unknown level %2."), {name, arg::quoted(s.level)}));
            return;
        }
        const auto it = m_regionIndex.find(s.region);
        if (s.region.empty()) {
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 names no region."), {name}));
            return;
        }
        if (it == m_regionIndex.end()) {
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 names the unknown region %2."), {name, arg::quoted(s.region)}));
            return;
        }
        const Region &region = m_home.regions[static_cast<size_t>(it->second)];
        const int regionLevel = m_home.levelIndex(region.level);
        if (regionLevel != level) {
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is on level %2, but its region %3 is on level %4."),
                            {name, levelArg(m_home, s.level), arg::quoted(s.region), levelArg(m_home, region.level)}));
            return;
        }
        if (!finitePoint(s.door)) {
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has a door position that is not a finite number."), {name}));
            return;
        }
        const std::vector<Point> &ring = m_rings[static_cast<size_t>(it->second)];
        if (ring.empty())
            return; // the region's own error says why
        const Real away = inside(s.door, ring) ? 0 : distanceToRing(s.door, ring);
        if (away > kStopDoorTolerance + 1e-9)
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1's door (%2, %3) is %4 m from its region %5; it must be within %6 m."),
                            {name, arg::number(s.door.x()), arg::number(s.door.y()), arg::number(away, 2),
                             arg::quoted(s.region), arg::number(kStopDoorTolerance, 2)}));
    }

    void time(const Connector &c, const char *what, Real seconds)
    {
        if (!(seconds >= 0) || !std::isfinite(seconds))
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1's %2 is %3 s; it must be a number of seconds, 0 or more."),
                            {connectorName(c), arg::words(what), arg::number(seconds)}));
    }

    void times(const Connector &c)
    {
        if (!c.isLift()) {
            time(c, "seconds", c.seconds);
            return;
        }
        time(c, "ride_seconds_per_level", c.rideSecondsPerLevel);
        time(c, "door_seconds", c.doorSeconds);
        time(c, "mean_wait_seconds", c.meanWaitSeconds);
        for (const TimeWindow &w : c.outOfService) {
            const IssueArg window = arg::text(say(QT_TRANSLATE_NOOP("Issue", "The out_of_service window %1–%2 of lift %3"),
                                                  {arg::words(timeText(w.start)), arg::words(timeText(w.end)), arg::quoted(c.id)}));
            if (!(w.start < w.end))
                error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 does not end after it starts."), {window}));
            else if (!(w.start >= 0 && w.end <= kDaySeconds))
                error(c.id, say(QT_TRANSLATE_NOOP("Issue", "%1 lies outside the day (00:00–24:00)."), {window}));
        }
    }

    const Home &m_home;
    const std::unordered_map<std::string, int> &m_regionIndex;
    const std::vector<std::vector<Point>> &m_rings;
    Issues &m_issues;
};

} // namespace

std::vector<int> regionLevels(const Home &home)
{
    std::vector<int> levels;
    levels.reserve(home.regions.size());
    for (const Region &r : home.regions)
        levels.push_back(home.levelIndex(r.level));
    return levels;
}

void addConnectorEdges(const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                       std::vector<std::vector<int>> &adjacency, bool robot)
{
    for (const Connector &c : home.connectors) {
        if (robot && !(c.isLift() && c.robotAllowed))
            continue;
        std::vector<int> stops;
        for (const ConnectorStop &s : c.stops)
            if (const auto it = regionIndex.find(s.region); it != regionIndex.end())
                stops.push_back(it->second);
        for (size_t i = 1; i < stops.size(); ++i) // a star joins them all
            if (stops[i] != stops[0]) {
                adjacency[static_cast<size_t>(stops[0])].push_back(stops[i]);
                adjacency[static_cast<size_t>(stops[i])].push_back(stops[0]);
            }
    }
}

void checkLevels(const Home &home, Issues &issues)
{
    const auto error = [&](const std::string &feature, IssueText text) { issues.push_back(Issue::error(feature, std::move(text))); };
    std::set<std::string> ids;
    for (const Level &level : home.levels) {
        if (level.id.empty())
            error("musb.levels", level.name.empty() ? say(QT_TRANSLATE_NOOP("Issue", "A level has no id."))
                                                    : say(QT_TRANSLATE_NOOP("Issue", "A level (%1) has no id."), {arg::words(level.name)}));
        else if (!ids.insert(level.id).second)
            error(level.id, say(QT_TRANSLATE_NOOP("Issue", "The level id %1 is used more than once."), {arg::words(inQuotes(level.id))}));
        if (!std::isfinite(level.elevation))
            error(level.id, say(QT_TRANSLATE_NOOP("Issue", "Level %1 has the elevation %2; it must be a number of metres."),
                                {arg::quoted(level.id), arg::number(level.elevation)}));
    }
    for (const Region &r : home.regions)
        if (home.levelIndex(r.level) < 0)
            error(r.id, say(QT_TRANSLATE_NOOP("Issue", "Region %1 is on the unknown level %2."), {arg::quoted(r.id), arg::quoted(r.level)}));
    for (const Doorway &d : home.doorways)
        if (home.levelIndex(d.level) < 0)
            error(d.id, say(QT_TRANSLATE_NOOP("Issue", "Doorway %1 is on the unknown level %2."), {arg::quoted(d.id), arg::quoted(d.level)}));
}

bool checkDoorwayLevels(const Home &home, const std::vector<int> &levelOf, const Doorway &door,
                        const std::vector<int> &named, Issues &issues)
{
    const auto error = [&](const std::string &feature, IssueText text) { issues.push_back(Issue::error(feature, std::move(text))); };
    const int level = home.levelIndex(door.level);
    if (level < 0)
        return false; // reported with the levels
    for (int r : named)
        if (levelOf[static_cast<size_t>(r)] < 0)
            return false; // likewise
    const auto levelId = [&](const std::string &id) { return levelArg(home, id); };
    const IssueArg name = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Doorway %1"), {arg::quoted(door.id)}));
    if (named.size() == 2 && levelOf[static_cast<size_t>(named[0])] != levelOf[static_cast<size_t>(named[1])]) {
        const Region &a = home.regions[static_cast<size_t>(named[0])], &b = home.regions[static_cast<size_t>(named[1])];
        error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 joins %2 on level %3 and %4 on level %5: a doorway across levels; "
                                                      "join levels with a lift or stairs."),
                           {name, arg::quoted(a.id), levelId(a.level), arg::quoted(b.id), levelId(b.level)}));
        return false;
    }
    for (int r : named) {
        const Region &region = home.regions[static_cast<size_t>(r)];
        if (levelOf[static_cast<size_t>(r)] != level) {
            error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is on level %2, but its region %3 is on level %4."),
                               {name, levelId(door.level), arg::quoted(region.id), levelId(region.level)}));
            return false;
        }
    }
    return true;
}

void checkConnectors(const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                     const std::vector<std::vector<Point>> &rings, Issues &issues)
{
    ConnectorChecker checker(home, regionIndex, rings, issues);
    for (const Connector &c : home.connectors)
        checker.check(c);
}

void warnUnreachableLevels(const Home &home, const std::vector<int> &levelOf, const std::vector<bool> &reached,
                           Issues &issues)
{
    if (home.levelCount() < 2)
        return;
    std::vector<int> regions(static_cast<size_t>(home.levelCount()), 0), hits(regions.size(), 0);
    for (size_t r = 0; r < levelOf.size(); ++r) {
        if (levelOf[r] < 0)
            continue;
        ++regions[static_cast<size_t>(levelOf[r])];
        hits[static_cast<size_t>(levelOf[r])] += reached[r] ? 1 : 0;
    }
    for (size_t l = 0; l < regions.size(); ++l) {
        const std::string &id = home.levels[l].id;
        if (regions[l] == 0)
            issues.push_back(Issue::warning(id, say(QT_TRANSLATE_NOOP("Issue", "Level %1 has no region."), {arg::quoted(id)})));
        else if (hits[l] == 0)
            issues.push_back(Issue::warning(
                id, say(QT_TRANSLATE_NOOP("Issue", "Level %1 cannot be reached by the robot from %2 (no lift it may ride stops "
                                                   "there, or the way to one is closed; the robot never takes stairs)."),
                        {arg::quoted(id), arg::quoted(home.robotStartRegion)})));
    }
}

} // namespace musb::levelchecks
