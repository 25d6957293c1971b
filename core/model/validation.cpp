#include "model/validation.h"

#include "model/geometry.h"
#include "model/levelchecks.h"
#include "model/validationtext.h"
#include "model/recurrence.h"

#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/correct.hpp>
#include <boost/geometry/algorithms/intersection.hpp>
#include <boost/geometry/algorithms/is_valid.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace musb {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {

using namespace validationtext;
namespace arg = issuearg;

IssueText say(const char *source, std::vector<IssueArg> args = {}) { return {source, std::move(args)}; }

/// A weekday as validation names it ("mon" … "sun"), in words the studio translates.
IssueArg weekdayText(Weekday day)
{
    static const char *const names[] = {QT_TRANSLATE_NOOP("Issue", "mon"), QT_TRANSLATE_NOOP("Issue", "tue"),
                                        QT_TRANSLATE_NOOP("Issue", "wed"), QT_TRANSLATE_NOOP("Issue", "thu"),
                                        QT_TRANSLATE_NOOP("Issue", "fri"), QT_TRANSLATE_NOOP("Issue", "sat"),
                                        QT_TRANSLATE_NOOP("Issue", "sun")};
    return arg::text(say(names[static_cast<int>(day)]));
}

/// "a", "a and b", "a, b and c", as validationtext::listing, in words the studio translates.
IssueText listingText(std::vector<IssueArg> items)
{
    if (items.size() <= 1)
        return say("%1", std::move(items));
    IssueText head = say("%1", {items.front()});
    for (size_t i = 1; i + 1 < items.size(); ++i)
        head = say(QT_TRANSLATE_NOOP("Issue", "%1, %2"), {arg::text(std::move(head)), items[i]});
    return say(QT_TRANSLATE_NOOP("Issue", "%1 and %2"), {arg::text(std::move(head)), items.back()});
}

using Tree = bgi::rtree<std::pair<Box, int>, bgi::rstar<16>>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;

/// The checks of SPEC §3, §4 and §9, collecting every issue.
class Validator final
{
public:
    explicit Validator(const Home &home) : m_home(home) {}
    Issues run();

private:
    void error(const std::string &feature, std::string message) { m_issues.push_back(Issue::error(feature, std::move(message))); }
    void warning(const std::string &feature, std::string message) { m_issues.push_back(Issue::warning(feature, std::move(message))); }
    void error(const std::string &feature, IssueText text) { m_issues.push_back(Issue::error(feature, std::move(text))); }
    void warning(const std::string &feature, IssueText text) { m_issues.push_back(Issue::warning(feature, std::move(text))); }

    bool checkSizes();
    void checkParameters();
    void positive(const std::string &feature, const char *what, Real value);
    void within(const std::string &feature, const char *what, Real value, Real low, Real high,
                const char *unit);
    void within(const std::string &feature, IssueArg what, Real value, Real low, Real high, const char *unit);
    void unitInterval(const std::string &feature, const char *what, Real value);
    void checkClasses();
    void checkIds();
    void checkRegions();
    void checkRegionGeometry(size_t r);
    void checkQuietWindows(const Region &region);
    void checkOverlaps();
    void checkDoorways();
    void checkDoorwayGeometry(const Doorway &door, const std::vector<int> &named);
    void checkStartRegion();
    void checkResidents();
    void checkSchedule(const Resident &resident);
    void checkItemOverlaps(const Resident &resident);
    void checkConnectivity();
    void checkReachability();
    std::vector<int> doorwayRegions(const Doorway &door) const;

    const Home &m_home;
    Issues m_issues;
    std::vector<std::vector<Point>> m_rings;  ///< open vertices of each region; empty if unusable
    std::vector<bool> m_validGeometry;        ///< passes every geometry check
    std::vector<Polygon> m_clean;             ///< deduplicated, corrected copies
    Tree m_tree;                              ///< boxes of the regions with usable rings
    std::unordered_map<std::string, int> m_regionIndex;
    std::vector<int> m_levelOf;               ///< level index of each region, -1 if unknown
};

Issues Validator::run()
{
    for (size_t r = 0; r < m_home.regions.size(); ++r)
        m_regionIndex.emplace(m_home.regions[r].id, static_cast<int>(r)); // first wins
    m_levelOf = levelchecks::regionLevels(m_home);
    checkParameters();
    if (!checkSizes())
        return std::move(m_issues);
    checkClasses();
    checkIds();
    levelchecks::checkLevels(m_home, m_issues);
    checkRegions();
    checkOverlaps();
    checkDoorways();
    levelchecks::checkConnectors(m_home, m_regionIndex, m_rings, m_issues);
    checkStartRegion();
    checkResidents();
    checkConnectivity();
    checkReachability();
    return std::move(m_issues);
}

// --- parameters ------------------------------------------------------------------------------

void Validator::positive(const std::string &feature, const char *what, Real value)
{
    if (!(value > 0) || !std::isfinite(value))
        error(feature, say(QT_TRANSLATE_NOOP("Issue", "%1 is %2; it must be a positive number."),
                           {arg::text(say(what)), arg::number(value)}));
}

/// A number that must lie in [low, high]: beyond, steps or sequences would not fit in memory or int.
void Validator::within(const std::string &feature, const char *what, Real value, Real low, Real high,
                       const char *unit)
{
    within(feature, arg::text(say(what)), value, low, high, unit);
}

void Validator::within(const std::string &feature, IssueArg what, Real value, Real low, Real high, const char *unit)
{
    if (value > 0 && std::isfinite(value) && !(value >= low && value <= high))
        error(feature, say(QT_TRANSLATE_NOOP("Issue", "%1 is %2 %3; it must lie between %4 and %5 %3."),
                           {std::move(what), arg::number(value), arg::words(unit), arg::number(low), arg::number(high)}));
}

bool Validator::checkSizes()
{
    const auto tooMany = [&](const std::string &feature, size_t count, size_t limit, const char *what) {
        if (count <= limit)
            return false;
        error(feature, say(QT_TRANSLATE_NOOP("Issue", "The home has %1 %2; at most %3 are supported."),
                           {arg::count(count), arg::text(say(what)), arg::count(limit)}));
        return true;
    };
    const bool regions = tooMany("features", m_home.regions.size(), kMaxRegions, QT_TRANSLATE_NOOP("Issue", "regions"));
    const bool residents = tooMany("residents", m_home.residents.size(), kMaxResidents, QT_TRANSLATE_NOOP("Issue", "residents"));
    return !regions && !residents;
}

void Validator::unitInterval(const std::string &feature, const char *what, Real value)
{
    if (!(value >= 0 && value <= 1))
        error(feature, say(QT_TRANSLATE_NOOP("Issue", "%1 is %2; it must lie between 0 and 1."), {arg::text(say(what)), arg::number(value)}));
}

void Validator::checkParameters()
{
    const Parameters &p = m_home.params;
    positive("musb.parameters.dt", QT_TRANSLATE_NOOP("Issue", "The planner step dt"), p.dt);
    positive("musb.parameters.analyzer_dt", QT_TRANSLATE_NOOP("Issue", "The schedule analyzer step analyzer_dt"), p.analyzerDt);
    positive("musb.parameters.learned_slot", QT_TRANSLATE_NOOP("Issue", "The learned-behaviour slot learned_slot"), p.learnedSlot);
    positive("musb.parameters.search_seconds_per_m2", QT_TRANSLATE_NOOP("Issue", "The search time search_seconds_per_m2"), p.searchSecondsPerM2);
    positive("musb.robot.speed", QT_TRANSLATE_NOOP("Issue", "The robot speed"), p.robotSpeed);
    positive("musb.robot.sensing_range", QT_TRANSLATE_NOOP("Issue", "The robot's sensing range"), p.sensingRange);
    within("musb.parameters.dt", QT_TRANSLATE_NOOP("Issue", "The planner step dt"), p.dt, 1, 3600, "s");
    within("musb.parameters.analyzer_dt", QT_TRANSLATE_NOOP("Issue", "The schedule analyzer step analyzer_dt"), p.analyzerDt, 1, 3600, "s");
    within("musb.parameters.learned_slot", QT_TRANSLATE_NOOP("Issue", "The learned-behaviour slot learned_slot"), p.learnedSlot, 1, kDaySeconds, "s");
    within("musb.parameters.search_seconds_per_m2", QT_TRANSLATE_NOOP("Issue", "The search time search_seconds_per_m2"), p.searchSecondsPerM2,
           1e-3, 3600, "s/m²");
    within("musb.robot.speed", QT_TRANSLATE_NOOP("Issue", "The robot speed"), p.robotSpeed, 0.01, 10, "m/s");
    within("musb.robot.sensing_range", QT_TRANSLATE_NOOP("Issue", "The robot's sensing range"), p.sensingRange, 1e-3, 1000, "m");
    unitInterval("musb.parameters.p_a", QT_TRANSLATE_NOOP("Issue", "The probability p_a of keeping an appointment"), p.pA);
    unitInterval("musb.parameters.a", QT_TRANSLATE_NOOP("Issue", "The rest attractivity factor a"), p.a);
    unitInterval("musb.parameters.b", QT_TRANSLATE_NOOP("Issue", "The drive attractivity factor b"), p.b);
    unitInterval("musb.parameters.gamma", QT_TRANSLATE_NOOP("Issue", "The discount factor gamma"), p.gamma);
    unitInterval("musb.parameters.alpha", QT_TRANSLATE_NOOP("Issue", "The learning rate alpha"), p.alpha);
    // musb-belief's (SPEC §13): a search sees someone there at most always, and a dwell lasts.
    unitInterval("musb.parameters.search_detect_prob", QT_TRANSLATE_NOOP("Issue", "musb-belief's search detection probability search_detect_prob"),
                 p.searchDetectProb);
    positive("musb.parameters.dwell_minutes", QT_TRANSLATE_NOOP("Issue", "musb-belief's dwell time dwell_minutes"), p.dwellMinutes);
    within("musb.parameters.dwell_minutes", QT_TRANSLATE_NOOP("Issue", "musb-belief's dwell time dwell_minutes"), p.dwellMinutes, 0.1, 1440, "min");
    if (p.cooldown < 0)
        error("musb.parameters.cooldown", say(QT_TRANSLATE_NOOP("Issue", "The search cool-down is %1; it must be 0 or more."),
                                              {arg::number(p.cooldown, 0)}));
    // SPEC §15: a weekday's own table needs at least one day of that weekday behind it.
    if (p.learnedMinDays < 1 || p.learnedMinDays > 366)
        error("musb.parameters.learned_min_days",
              say(QT_TRANSLATE_NOOP("Issue", "A weekday's learned table is used after %1 days of it; it must be from 1 to 366."),
                  {arg::number(p.learnedMinDays, 0)}));
}

// --- classes and ids -------------------------------------------------------------------------

void Validator::checkClasses()
{
    std::vector<IssueArg> privates;
    std::set<std::string> seen;
    Real sum = m_home.ownRoomWeight;
    bool weightsFinite = std::isfinite(m_home.ownRoomWeight);
    if (!(m_home.ownRoomWeight >= 0))
        error("musb.own_room_weight", say(QT_TRANSLATE_NOOP("Issue", "The own-room weight is %1; a spare-time weight must not be negative."),
                                          {arg::number(m_home.ownRoomWeight)}));
    for (const RoomClass &c : m_home.classes) {
        if (c.id.empty())
            error("musb.room_classes", say(QT_TRANSLATE_NOOP("Issue", "A room class has no id.")));
        else if (!seen.insert(c.id).second)
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "The room class id %1 is used more than once."), {arg::words(inQuotes(c.id))}));
        if (c.isPrivate)
            privates.push_back(arg::quoted(c.id));
        if (!(c.spareTimeWeight >= 0))
            error(c.id, say(QT_TRANSLATE_NOOP("Issue", "Room class %1 has the spare-time weight %2; a spare-time weight must not be negative."),
                            {arg::quoted(c.id), arg::number(c.spareTimeWeight)}));
        weightsFinite = weightsFinite && std::isfinite(c.spareTimeWeight);
        sum += c.spareTimeWeight;
    }
    if (privates.empty())
        error("musb.room_classes", say(QT_TRANSLATE_NOOP("Issue", "No room class is marked private; exactly one class must be the residents' private rooms.")));
    else if (privates.size() > 1)
        error("musb.room_classes", say(QT_TRANSLATE_NOOP("Issue", "The room classes %1 are all marked private; exactly one class may be."),
                                       {arg::text(listingText(std::move(privates)))}));
    if (weightsFinite && !(sum > 0))
        error("musb.room_classes", say(QT_TRANSLATE_NOOP("Issue", "The spare-time weights (own-room weight included) sum to %1; they must sum to more than 0."),
                                       {arg::number(sum)}));
}

void Validator::checkIds()
{
    std::set<std::string> features;
    const bool building = !m_home.connectors.empty();
    const auto check = [&](const std::string &id, const char *what) {
        if (id.empty())
            error("musb.features", building ? say(QT_TRANSLATE_NOOP("Issue", "A %1 has no id; every region, doorway, lift and staircase needs one."), {arg::text(say(what))})
                                            : say(QT_TRANSLATE_NOOP("Issue", "A %1 has no id; every region and doorway needs one."), {arg::text(say(what))}));
        else if (!features.insert(id).second)
            error(id, building ? say(QT_TRANSLATE_NOOP("Issue", "The id %1 is used by more than one feature; ids must be unique."), {arg::words(inQuotes(id))})
                               : say(QT_TRANSLATE_NOOP("Issue", "The id %1 is used by more than one region or doorway; ids must be unique."), {arg::words(inQuotes(id))}));
    };
    for (const Region &r : m_home.regions)
        check(r.id, QT_TRANSLATE_NOOP("Issue", "region"));
    for (const Doorway &d : m_home.doorways)
        check(d.id, QT_TRANSLATE_NOOP("Issue", "doorway"));
    for (const Connector &c : m_home.connectors)
        check(c.id, c.isLift() ? QT_TRANSLATE_NOOP("Issue", "lift") : QT_TRANSLATE_NOOP("Issue", "staircase"));
    std::set<std::string> residents;
    for (const Resident &r : m_home.residents) {
        if (r.id.empty())
            error("residents", r.name.empty() ? say(QT_TRANSLATE_NOOP("Issue", "A resident has no id."))
                                              : say(QT_TRANSLATE_NOOP("Issue", "A resident (%1) has no id."), {arg::words(r.name)}));
        else if (!residents.insert(r.id).second)
            error(r.id, say(QT_TRANSLATE_NOOP("Issue", "The resident id %1 is used more than once."), {arg::words(inQuotes(r.id))}));
    }
}

// --- regions ---------------------------------------------------------------------------------

void Validator::checkRegions()
{
    const size_t n = m_home.regions.size();
    m_rings.assign(n, {});
    m_validGeometry.assign(n, false);
    m_clean.assign(n, {});
    std::vector<std::pair<Box, int>> boxes;
    for (size_t r = 0; r < n; ++r) {
        const Region &region = m_home.regions[r];
        if (!m_home.findClass(region.classId))
            error(region.id, region.classId.empty()
                                 ? say(QT_TRANSLATE_NOOP("Issue", "Region %1 has no room class."), {arg::quoted(region.id)})
                                 : say(QT_TRANSLATE_NOOP("Issue", "Region %1 has the unknown room class %2."),
                                       {arg::quoted(region.id), arg::quoted(region.classId)}));
        checkQuietWindows(region);
        checkRegionGeometry(r);
        if (m_rings[r].size() >= 3)
            boxes.emplace_back(boundingBox(m_rings[r]), static_cast<int>(r));
    }
    m_tree = Tree(boxes);
}

void Validator::checkRegionGeometry(size_t r)
{
    const Region &region = m_home.regions[r];
    const IssueArg named = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Region %1"), {arg::quoted(region.id)}));
    if (!isFinite(region.polygon.outer())) {
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has a coordinate that is not a finite number."), {named}));
        return;
    }
    if (region.polygon.outer().size() > kMaxPolygonVertices + 1) { // the ring repeats its first corner
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 corner points; at most %3 are supported."),
                             {named, arg::count(region.polygon.outer().size()), arg::count(kMaxPolygonVertices)}));
        return;
    }
    for (const Point &p : region.polygon.outer())
        if (std::abs(p.x()) > kMaxCoordinate || std::abs(p.y()) > kMaxCoordinate) {
            error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has the corner (%2, %3), farther than %4 km from the origin; coordinates are metres on one floor."),
                                 {named, arg::number(p.x()), arg::number(p.y()), arg::number(kMaxCoordinate / 1000)}));
            return;
        }
    if (!region.polygon.inners().empty())
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has a hole; regions with holes are not supported, split it into simple polygons."),
                             {named}));
    const std::vector<Point> ring = openVertices(region.polygon.outer());
    if (ring.size() < 3) {
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has %2 distinct corner points; a region needs at least 3 (it is degenerate)."),
                             {named, arg::count(ring.size())}));
        return;
    }
    m_rings[r] = ring;
    Polygon &clean = m_clean[r];
    clean.outer().assign(ring.begin(), ring.end());
    clean.outer().push_back(ring.front());
    bg::correct(clean);
    // Zero width first (all corners on one line), then a crossing outline: a symmetric bow-tie
    // has a signed area of 0 too, but its fan of triangles does not.
    Real fan = 0;
    for (size_t i = 1; i + 1 < ring.size(); ++i)
        fan += std::abs(cross(ring[0], ring[i], ring[i + 1])) / 2;
    if (fan < kOverlapTolerance) {
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has an area of %2 m²; it is degenerate (at least %3 m² are needed)."),
                             {named, arg::number(fan, 4), arg::number(kOverlapTolerance, 2)}));
        return;
    }
    bg::validity_failure_type failure = bg::no_failure;
    const bool valid = bg::is_valid(clean, failure);
    if (selfIntersects(ring) || failure == bg::failure_self_intersections) {
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is self-intersecting: its outline crosses or touches itself; it must be a simple polygon."),
                             {named}));
        return;
    }
    const Real area = std::abs(bg::area(clean));
    if (area < kOverlapTolerance) {
        error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has an area of %2 m²; it is degenerate (at least %3 m² are needed)."),
                             {named, arg::number(area, 4), arg::number(kOverlapTolerance, 2)}));
        return;
    }
    if (!valid && failure != bg::failure_duplicate_points) {
        error(region.id, failure == bg::failure_spikes
                             ? say(QT_TRANSLATE_NOOP("Issue", "%1 has a spike (an edge that turns back on itself); its outline must be a simple polygon."), {named})
                             : say(QT_TRANSLATE_NOOP("Issue", "%1 is not a simple polygon (its outline touches itself)."), {named}));
        return;
    }
    m_validGeometry[r] = true;
}

void Validator::checkQuietWindows(const Region &region)
{
    for (const TimeWindow &w : region.robotQuiet) {
        const IssueArg window = arg::text(say(QT_TRANSLATE_NOOP("Issue", "The robot_quiet window %1–%2 of region %3"),
                                              {arg::words(timeText(w.start)), arg::words(timeText(w.end)), arg::quoted(region.id)}));
        if (!(w.start < w.end))
            error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 does not end after it starts."), {window}));
        else if (!(w.start >= 0 && w.end <= kDaySeconds))
            error(region.id, say(QT_TRANSLATE_NOOP("Issue", "%1 lies outside the day (00:00–24:00)."), {window}));
    }
}

void Validator::checkOverlaps()
{
    for (size_t r = 0; r < m_clean.size(); ++r) {
        if (!m_validGeometry[r])
            continue;
        const Box box = boundingBox(m_rings[r]);
        for (auto it = m_tree.qbegin(bgi::intersects(box)); it != m_tree.qend(); ++it) {
            const size_t s = static_cast<size_t>(it->second);
            if (s <= r || !m_validGeometry[s] || m_levelOf[s] != m_levelOf[r]) // levels overlap in plan
                continue;
            // Boxes that only touch cannot hide more than the tolerance of shared area.
            Box common;
            if (!bg::intersection(box, it->first, common) || bg::area(common) <= kOverlapTolerance)
                continue;
            MultiPolygon shared;
            try {
                bg::intersection(m_clean[r], m_clean[s], shared);
            } catch (const std::exception &) {
                continue; // Boost.Geometry refuses input it considers invalid; already reported
            }
            const Real area = std::abs(bg::area(shared));
            if (area > kOverlapTolerance)
                error(m_home.regions[r].id,
                      say(QT_TRANSLATE_NOOP("Issue", "Regions %1 and %2 overlap by %3 m²; regions must not overlap (at most %4 m² shared)."),
                          {arg::quoted(m_home.regions[r].id), arg::quoted(m_home.regions[s].id), arg::number(area, 2),
                           arg::number(kOverlapTolerance, 2)}));
        }
    }
}

// --- doorways --------------------------------------------------------------------------------

/// The regions whose boundary the doorway lies on: both ends and the middle within 0.05 m.
std::vector<int> Validator::doorwayRegions(const Doorway &door) const
{
    const Point mid((door.a.x() + door.b.x()) / 2, (door.a.y() + door.b.y()) / 2);
    const Real t = kDoorTolerance + 1e-9;
    const Box box(Point(std::min(door.a.x(), door.b.x()) - t, std::min(door.a.y(), door.b.y()) - t),
                  Point(std::max(door.a.x(), door.b.x()) + t, std::max(door.a.y(), door.b.y()) + t));
    const int level = m_home.levelIndex(door.level);
    std::vector<int> on;
    for (auto it = m_tree.qbegin(bgi::intersects(box)); it != m_tree.qend(); ++it) {
        if (m_levelOf[static_cast<size_t>(it->second)] != level)
            continue;
        const std::vector<Point> &ring = m_rings[static_cast<size_t>(it->second)];
        if (distanceToRing(door.a, ring) <= t && distanceToRing(door.b, ring) <= t && distanceToRing(mid, ring) <= t)
            on.push_back(it->second);
    }
    std::sort(on.begin(), on.end());
    return on;
}

void Validator::checkDoorways()
{
    for (const Doorway &door : m_home.doorways) {
        const IssueArg name = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Doorway %1"), {arg::quoted(door.id)}));
        if (!finitePoint(door.a) || !finitePoint(door.b)) {
            error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has a coordinate that is not a finite number."), {name}));
            continue;
        }
        const Real len = distance(door.a, door.b);
        if (len < kMinDoorLength)
            error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is %2 m long; a doorway must be at least %3 m."),
                               {name, arg::number(len, 2), arg::number(kMinDoorLength, 2)}));
        std::vector<int> named;
        for (const std::string &id : door.between) {
            const auto it = m_regionIndex.find(id);
            if (id.empty())
                error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 does not name the two regions it joins (\"between\" is incomplete)."), {name}));
            else if (it == m_regionIndex.end())
                error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 names the unknown region %2."), {name, arg::quoted(id)}));
            else
                named.push_back(it->second);
        }
        if (named.size() == 2 && named[0] == named[1]) {
            error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 names region %2 twice; a doorway joins two different regions."),
                               {name, arg::quoted(door.between[0])}));
            named.pop_back();
        }
        if (!levelchecks::checkDoorwayLevels(m_home, m_levelOf, door, named, m_issues))
            continue;
        checkDoorwayGeometry(door, named);
    }
}

void Validator::checkDoorwayGeometry(const Doorway &door, const std::vector<int> &named)
{
    const IssueArg name = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Doorway %1"), {arg::quoted(door.id)}));
    for (int r : named) {
        const std::vector<Point> &ring = m_rings[static_cast<size_t>(r)];
        if (ring.empty())
            continue; // the region's own error says why
        const Real da = distanceToRing(door.a, ring);
        const Real db = distanceToRing(door.b, ring);
        if (da > kDoorTolerance + 1e-9 || db > kDoorTolerance + 1e-9)
            error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 is not on the boundary of region %2: its ends are %3 m and %4 m away from it; both must be within %5 m."),
                               {name, arg::quoted(m_home.regions[static_cast<size_t>(r)].id), arg::number(da, 2),
                                arg::number(db, 2), arg::number(kDoorTolerance, 2)}));
    }
    const std::vector<int> on = doorwayRegions(door);
    std::vector<IssueArg> onIds;
    for (int r : on)
        onIds.push_back(arg::quoted(m_home.regions[static_cast<size_t>(r)].id));
    std::vector<int> sortedNamed = named;
    std::sort(sortedNamed.begin(), sortedNamed.end());
    if (on.size() > 2)
        error(door.id, say(QT_TRANSLATE_NOOP("Issue", "%1 lies on the boundaries of %2 regions (%3); it is not on the shared boundary of exactly two regions."),
                           {name, arg::count(on.size()), arg::text(listingText(onIds))}));
    else if (on != sortedNamed && named.size() == 2)
        error(door.id, on.empty()
                           ? say(QT_TRANSLATE_NOOP("Issue", "%1 is said to join %2 and %3, but it lies on no region's boundary."),
                                 {name, arg::quoted(door.between[0]), arg::quoted(door.between[1])})
                           : say(QT_TRANSLATE_NOOP("Issue", "%1 is said to join %2 and %3, but it lies on the boundary of %4."),
                                 {name, arg::quoted(door.between[0]), arg::quoted(door.between[1]),
                                  arg::text(listingText(onIds))}));
}

void Validator::checkStartRegion()
{
    const std::string &start = m_home.robotStartRegion;
    if (start.empty()) {
        if (!m_home.regions.empty())
            error("musb.robot.start_region",
                  say(QT_TRANSLATE_NOOP("Issue", "robot.start_region is missing; name the region where the robot waits.")));
    } else if (!m_regionIndex.count(start)) {
        error("musb.robot.start_region",
              say(QT_TRANSLATE_NOOP("Issue", "robot.start_region names the unknown region %1."), {arg::quoted(start)}));
    }
}

// --- residents -------------------------------------------------------------------------------

void Validator::checkResidents()
{
    std::map<std::string, std::string> owner; // private room → first resident living there
    for (const Resident &resident : m_home.residents) {
        const IssueArg named = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Resident %1"), {arg::quoted(resident.id)}));
        if (!(resident.speed > 0) || !std::isfinite(resident.speed))
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has the speed %2 m/s; it must be positive."),
                                   {named, arg::number(resident.speed)}));
        else
            within(resident.id, arg::text(say(QT_TRANSLATE_NOOP("Issue", "%1's speed"), {named})), resident.speed, 0.01, 10, "m/s");
        const Region *room = m_home.findRegion(resident.room);
        const RoomClass *cls = room ? m_home.findClass(room->classId) : nullptr;
        if (resident.room.empty())
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1 has no private room."), {named}));
        else if (!room)
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1's room %2 is not a region of the floor."),
                                   {named, arg::quoted(resident.room)}));
        else if (cls && !cls->isPrivate)
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1's room %2 is of class %3, not the private class."),
                                   {named, arg::quoted(resident.room), arg::quoted(cls->id)}));
        else if (const auto [it, fresh] = owner.emplace(resident.room, resident.id); !fresh)
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "Residents %1 and %2 share the private room %3; each resident has a room of their own."),
                                   {arg::quoted(it->second), arg::quoted(resident.id), arg::quoted(resident.room)}));
        for (const Absence &a : resident.absent)
            if (a.to < a.from)
                error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1's absence from %2 to %3 ends before it starts."),
                                       {named, arg::words(a.from.toString()), arg::words(a.to.toString())}));
        checkSchedule(resident);
    }
    for (const Region &region : m_home.regions) {
        const RoomClass *cls = m_home.findClass(region.classId);
        if (cls && cls->isPrivate && !owner.count(region.id))
            warning(region.id, say(QT_TRANSLATE_NOOP("Issue", "Private room %1 has no resident."), {arg::quoted(region.id)}));
    }
}

bool usableItem(const ScheduleItem &item)
{
    return std::isfinite(item.start) && std::isfinite(item.end) && item.start < item.end;
}

IssueArg itemText(const ScheduleItem &item)
{
    const std::string times = timeText(item.start) + "–" + timeText(item.end);
    return arg::text(item.title.empty()
                         ? say(QT_TRANSLATE_NOOP("Issue", "an appointment (%1)"), {arg::words(times)})
                         : say(QT_TRANSLATE_NOOP("Issue", "%1 (%2)"), {arg::words(inQuotes(item.title)), arg::words(times)}));
}

void Validator::checkSchedule(const Resident &resident)
{
    for (const ScheduleItem &item : resident.schedule) {
        const IssueArg what = arg::text(say(QT_TRANSLATE_NOOP("Issue", "Resident %1's %2"), {arg::quoted(resident.id), itemText(item)}));
        if (!m_regionIndex.count(item.region))
            error(resident.id, item.region.empty()
                                   ? say(QT_TRANSLATE_NOOP("Issue", "%1 has no region."), {what})
                                   : say(QT_TRANSLATE_NOOP("Issue", "%1 is in the unknown region %2."), {what, arg::quoted(item.region)}));
        if (!(item.start < item.end))
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1 does not end after it starts."), {what}));
        else if (!(item.start >= 0 && item.end <= kDaySeconds))
            error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "%1 lies outside the day (00:00–24:00)."), {what}));
    }
    checkItemOverlaps(resident);
}

/// Pairs (i, j), i < j, of items whose [start, end) intervals intersect.
std::vector<std::pair<size_t, size_t>> overlappingPairs(const std::vector<const ScheduleItem *> &items,
                                                         const std::vector<size_t> &ids)
{
    std::vector<size_t> order(items.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return items[x]->start < items[y]->start; });
    std::vector<std::pair<size_t, size_t>> pairs;
    for (size_t i = 0; i < order.size(); ++i)
        for (size_t j = i + 1; j < order.size() && items[order[j]]->start < items[order[i]]->end; ++j)
            pairs.emplace_back(std::min(ids[order[i]], ids[order[j]]), std::max(ids[order[i]], ids[order[j]]));
    return pairs;
}

void Validator::checkItemOverlaps(const Resident &resident)
{
    const auto &schedule = resident.schedule;
    const auto pairsOn = [&](Weekday w, const std::optional<Date> &date) {
        std::vector<const ScheduleItem *> items;
        std::vector<size_t> ids;
        for (size_t i = 0; i < schedule.size(); ++i)
            if (usableItem(schedule[i]) && (recursOn(schedule[i], w) || (date && schedule[i].date == date))) {
                items.push_back(&schedule[i]);
                ids.push_back(i);
            }
        return overlappingPairs(items, ids);
    };
    const auto report = [&](const std::pair<size_t, size_t> &p, IssueText when) {
        error(resident.id, say(QT_TRANSLATE_NOOP("Issue", "Resident %1's %2 and %3 overlap %4."),
                               {arg::quoted(resident.id), itemText(schedule[p.first]), itemText(schedule[p.second]),
                                arg::text(std::move(when))}));
    };
    // Recurring items, weekday by weekday; one message per pair naming the weekdays.
    std::map<std::pair<size_t, size_t>, std::vector<IssueArg>> weekly;
    for (int d = 0; d < 7; ++d)
        for (const auto &p : pairsOn(static_cast<Weekday>(d), std::nullopt))
            weekly[p].push_back(weekdayText(static_cast<Weekday>(d)));
    for (const auto &[p, days] : weekly)
        report(p, days.size() == 7 ? say(QT_TRANSLATE_NOOP("Issue", "every day"))
                                   : say(QT_TRANSLATE_NOOP("Issue", "on %1"), {arg::text(listingText(days))}));
    // Dated items, with the recurring items of their weekday.
    std::set<Date> dates;
    for (const ScheduleItem &item : schedule)
        if (item.date)
            dates.insert(*item.date);
    for (const Date &date : dates)
        for (const auto &p : pairsOn(date.weekday(), date))
            if (schedule[p.first].date || schedule[p.second].date)
                report(p, say(QT_TRANSLATE_NOOP("Issue", "on %1"), {arg::words(date.toString())}));
}

// --- graph -----------------------------------------------------------------------------------

/// Adjacency of the regions over doorways naming two known, different regions, and over the lifts
/// and stairs (for the robot: the lifts it may ride).
std::vector<std::vector<int>> doorwayGraph(const Home &home, const std::unordered_map<std::string, int> &index,
                                           bool robot)
{
    std::vector<std::vector<int>> adjacency(home.regions.size());
    for (const Doorway &door : home.doorways) {
        const auto a = index.find(door.between[0]);
        const auto b = index.find(door.between[1]);
        if (a == index.end() || b == index.end() || a->second == b->second || (robot && door.closed))
            continue;
        adjacency[static_cast<size_t>(a->second)].push_back(b->second);
        adjacency[static_cast<size_t>(b->second)].push_back(a->second);
    }
    levelchecks::addConnectorEdges(home, index, adjacency, robot);
    return adjacency;
}

/// Component label per region; passable(r) false keeps r out of every walk but its own.
template<typename Passable>
std::vector<int> componentsOf(const std::vector<std::vector<int>> &adjacency, Passable passable)
{
    std::vector<int> label(adjacency.size(), -1);
    int next = 0;
    for (size_t s = 0; s < adjacency.size(); ++s) {
        if (label[s] >= 0)
            continue;
        label[s] = next;
        std::vector<int> stack{static_cast<int>(s)};
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            if (!passable(u))
                continue;
            for (int v : adjacency[static_cast<size_t>(u)])
                if (label[static_cast<size_t>(v)] < 0 && passable(v)) {
                    label[static_cast<size_t>(v)] = next;
                    stack.push_back(v);
                }
        }
        ++next;
    }
    return label;
}

void Validator::checkConnectivity()
{
    const auto adjacency = doorwayGraph(m_home, m_regionIndex, false);
    const auto label = componentsOf(adjacency, [](int) { return true; });
    std::vector<std::vector<int>> parts;
    for (size_t r = 0; r < label.size(); ++r) {
        if (static_cast<size_t>(label[r]) >= parts.size())
            parts.resize(static_cast<size_t>(label[r]) + 1);
        parts[static_cast<size_t>(label[r])].push_back(static_cast<int>(r));
    }
    if (parts.size() <= 1)
        return;
    // The main part is the robot's (or else the largest); every other part is cut off from it.
    const auto start = m_regionIndex.find(m_home.robotStartRegion);
    size_t main = 0;
    for (size_t i = 1; i < parts.size(); ++i)
        if (parts[i].size() > parts[main].size())
            main = i;
    if (start != m_regionIndex.end())
        main = static_cast<size_t>(label[static_cast<size_t>(start->second)]);
    std::vector<IssueArg> sizes;
    for (const auto &part : parts)
        sizes.push_back(arg::count(part.size()));
    for (size_t i = 0; i < parts.size(); ++i) {
        if (i == main)
            continue;
        const std::string &first = m_home.regions[static_cast<size_t>(parts[i].front())].id;
        if (parts[i].size() == 1 && adjacency[static_cast<size_t>(parts[i].front())].empty()) {
            warning(first, say(QT_TRANSLATE_NOOP("Issue", "Region %1 has no doorway; nobody can reach it."), {arg::quoted(first)}));
            continue;
        }
        std::vector<IssueArg> ids;
        for (int r : parts[i])
            ids.push_back(arg::quoted(m_home.regions[static_cast<size_t>(r)].id));
        const size_t cut = ids.size();
        warning(first, say(cut == 1 ? QT_TRANSLATE_NOOP("Issue", "The doorway graph is not connected (parts of %1 regions): %2 is cut off from the rest of the floor.")
                                    : QT_TRANSLATE_NOOP("Issue", "The doorway graph is not connected (parts of %1 regions): %2 are cut off from the rest of the floor."),
                           {arg::text(listingText(sizes)), arg::text(listingText(std::move(ids)))}));
    }
}

void Validator::checkReachability()
{
    const auto start = m_regionIndex.find(m_home.robotStartRegion);
    if (start == m_regionIndex.end())
        return;
    const auto adjacency = doorwayGraph(m_home, m_regionIndex, true);
    const auto allowed = [&](int r) { return m_home.regions[static_cast<size_t>(r)].robotAllowed; };
    const auto label = componentsOf(adjacency, allowed);
    const int home = label[static_cast<size_t>(start->second)];
    for (const Resident &resident : m_home.residents) {
        const auto room = m_regionIndex.find(resident.room);
        if (room == m_regionIndex.end())
            continue;
        const size_t r = static_cast<size_t>(room->second);
        if (label[r] != home || (!allowed(room->second) && room->second != start->second))
            warning(resident.id, say(QT_TRANSLATE_NOOP("Issue", "Resident %1's room %2 cannot be reached by the robot from %3 (closed doorways, regions the robot may not enter, or no doorway in between)."),
                                     {arg::quoted(resident.id), arg::quoted(resident.room), arg::quoted(m_home.robotStartRegion)}));
    }
    std::vector<bool> reached(m_home.regions.size());
    for (size_t r = 0; r < reached.size(); ++r)
        reached[r] = label[r] == home && (allowed(static_cast<int>(r)) || static_cast<int>(r) == start->second);
    levelchecks::warnUnreachableLevels(m_home, m_levelOf, reached, m_issues);
}

} // namespace

Issues validate(const Home &home)
{
    return Validator(home).run();
}

} // namespace musb
