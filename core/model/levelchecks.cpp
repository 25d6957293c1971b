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

std::string levelText(const Home &home, const std::string &level)
{
    return inQuotes(level.empty() ? home.firstLevelId() : level);
}

std::string connectorName(const Connector &c)
{
    return (c.isLift() ? "Lift " : "Stairs ") + inQuotes(c.id);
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
        const std::string name = connectorName(c);
        if (c.isLift() && c.stops.size() < 2)
            error(c.id, name + " has " + std::to_string(c.stops.size())
                            + (c.stops.size() == 1 ? " stop" : " stops") + "; a lift needs at least two.");
        if (!c.isLift() && c.stops.size() != 2)
            error(c.id, name + " has " + std::to_string(c.stops.size())
                            + (c.stops.size() == 1 ? " stop" : " stops") + "; a staircase has exactly two.");
        std::set<int> levels;
        for (size_t i = 0; i < c.stops.size(); ++i) {
            const int level = m_home.levelIndex(c.stops[i].level);
            if (level >= 0 && !levels.insert(level).second)
                error(c.id, name + " has two stops on level " + levelText(m_home, c.stops[i].level)
                                + "; it has at most one stop per level.");
            stop(c, i, level);
        }
        times(c);
    }

private:
    void error(const std::string &feature, std::string message) { m_issues.push_back(Issue::error(feature, std::move(message))); }

    void stop(const Connector &c, size_t i, int level)
    {
        const ConnectorStop &s = c.stops[i];
        const std::string name = connectorName(c) + "'s stop " + std::to_string(i + 1);
        if (level < 0) {
            error(c.id, name + " is on the unknown level " + inQuotes(s.level) + ".");
            return;
        }
        const auto it = m_regionIndex.find(s.region);
        if (s.region.empty()) {
            error(c.id, name + " names no region.");
            return;
        }
        if (it == m_regionIndex.end()) {
            error(c.id, name + " names the unknown region " + inQuotes(s.region) + ".");
            return;
        }
        const Region &region = m_home.regions[static_cast<size_t>(it->second)];
        const int regionLevel = m_home.levelIndex(region.level);
        if (regionLevel != level) {
            error(c.id, name + " is on level " + levelText(m_home, s.level) + ", but its region " + inQuotes(s.region)
                            + " is on level " + levelText(m_home, region.level) + ".");
            return;
        }
        if (!finitePoint(s.door)) {
            error(c.id, name + " has a door position that is not a finite number.");
            return;
        }
        const std::vector<Point> &ring = m_rings[static_cast<size_t>(it->second)];
        if (ring.empty())
            return; // the region's own error says why
        const Real away = inside(s.door, ring) ? 0 : distanceToRing(s.door, ring);
        if (away > kStopDoorTolerance + 1e-9)
            error(c.id, name + "'s door (" + plain(s.door.x()) + ", " + plain(s.door.y()) + ") is " + number(away)
                            + " m from its region " + inQuotes(s.region) + "; it must be within "
                            + number(kStopDoorTolerance) + " m.");
    }

    void time(const Connector &c, const char *what, Real seconds)
    {
        if (!(seconds >= 0) || !std::isfinite(seconds))
            error(c.id, connectorName(c) + "'s " + what + " is " + plain(seconds)
                            + " s; it must be a number of seconds, 0 or more.");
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
            const std::string window = "The out_of_service window " + timeText(w.start) + "–" + timeText(w.end)
                                       + " of lift " + inQuotes(c.id);
            if (!(w.start < w.end))
                error(c.id, window + " does not end after it starts.");
            else if (!(w.start >= 0 && w.end <= kDaySeconds))
                error(c.id, window + " lies outside the day (00:00–24:00).");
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
    const auto error = [&](const std::string &feature, std::string message) {
        issues.push_back(Issue::error(feature, std::move(message)));
    };
    std::set<std::string> ids;
    for (const Level &level : home.levels) {
        if (level.id.empty())
            error("musb.levels", "A level" + (level.name.empty() ? std::string() : " (" + level.name + ")")
                                     + " has no id.");
        else if (!ids.insert(level.id).second)
            error(level.id, "The level id " + inQuotes(level.id) + " is used more than once.");
        if (!std::isfinite(level.elevation))
            error(level.id, "Level " + inQuotes(level.id) + " has the elevation " + plain(level.elevation)
                                + "; it must be a number of metres.");
    }
    for (const Region &r : home.regions)
        if (home.levelIndex(r.level) < 0)
            error(r.id, "Region " + inQuotes(r.id) + " is on the unknown level " + inQuotes(r.level) + ".");
    for (const Doorway &d : home.doorways)
        if (home.levelIndex(d.level) < 0)
            error(d.id, "Doorway " + inQuotes(d.id) + " is on the unknown level " + inQuotes(d.level) + ".");
}

bool checkDoorwayLevels(const Home &home, const std::vector<int> &levelOf, const Doorway &door,
                        const std::vector<int> &named, Issues &issues)
{
    const auto error = [&](const std::string &feature, std::string message) {
        issues.push_back(Issue::error(feature, std::move(message)));
    };
    const int level = home.levelIndex(door.level);
    if (level < 0)
        return false; // reported with the levels
    for (int r : named)
        if (levelOf[static_cast<size_t>(r)] < 0)
            return false; // likewise
    const auto levelId = [&](const std::string &id) { return levelText(home, id); };
    const std::string name = "Doorway " + inQuotes(door.id);
    if (named.size() == 2 && levelOf[static_cast<size_t>(named[0])] != levelOf[static_cast<size_t>(named[1])]) {
        const Region &a = home.regions[static_cast<size_t>(named[0])], &b = home.regions[static_cast<size_t>(named[1])];
        error(door.id, name + " joins " + inQuotes(a.id) + " on level " + levelId(a.level) + " and " + inQuotes(b.id)
                           + " on level " + levelId(b.level)
                           + ": a doorway across levels; join levels with a lift or stairs.");
        return false;
    }
    for (int r : named) {
        const Region &region = home.regions[static_cast<size_t>(r)];
        if (levelOf[static_cast<size_t>(r)] != level) {
            error(door.id, name + " is on level " + levelId(door.level) + ", but its region " + inQuotes(region.id)
                               + " is on level " + levelId(region.level) + ".");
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
            issues.push_back(Issue::warning(id, "Level " + inQuotes(id) + " has no region."));
        else if (hits[l] == 0)
            issues.push_back(Issue::warning(
                id, "Level " + inQuotes(id) + " cannot be reached by the robot from " + inQuotes(home.robotStartRegion)
                        + " (no lift it may ride stops there, or the way to one is closed; the robot never takes stairs)."));
    }
}

} // namespace musb::levelchecks
