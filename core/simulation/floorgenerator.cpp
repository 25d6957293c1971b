#include "simulation/floorgenerator.h"

#include "simulation/schedulegenerator.h"

#include <boost/geometry/algorithms/correct.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace musb {

namespace {

constexpr Real kCorridorWidth = 2.4;
constexpr Real kRoomWidth = 3.5; ///< along the corridor
constexpr Real kPrivateDoor = 0.9;
constexpr Real kWideDoor = 1.2;   ///< shower, nurse, visit: wheelchair and bed width
constexpr Real kDoubleDoor = 1.8; ///< games and TV rooms
constexpr Real kGardenDoor = 1.5;

/// Rounds to the file's 6 decimals so that a generated Home equals the one read back.
Real snap(Real v)
{
    const Real r = std::round(v * 1e6) / 1e6;
    return r == 0 ? 0 : r; // no "-0"
}

std::string numbered(const char *prefix, int n, int width)
{
    std::string digitsText = std::to_string(n);
    if (static_cast<int>(digitsText.size()) < width)
        digitsText.insert(0, static_cast<size_t>(width) - digitsText.size(), '0');
    return prefix + digitsText;
}

int digits(int n) { return n < 10 ? 1 : 1 + digits(n / 10); }

/// An axis-aligned room before it becomes a polygon.
struct Rect final
{
    Real x0, y0, x1, y1;
};

/// The shared boundary of two touching rectangles as a segment (length 0 if they only meet at a
/// corner or do not touch).
struct SharedEdge final
{
    Point a, b;
    Real length = 0;
};

SharedEdge sharedEdge(const Rect &p, const Rect &q)
{
    constexpr Real eps = 1e-9;
    const Real ix0 = std::max(p.x0, q.x0), ix1 = std::min(p.x1, q.x1);
    const Real iy0 = std::max(p.y0, q.y0), iy1 = std::min(p.y1, q.y1);
    if (std::abs(ix1 - ix0) < eps && iy1 - iy0 > eps)
        return {Point(ix0, iy0), Point(ix0, iy1), iy1 - iy0};
    if (std::abs(iy1 - iy0) < eps && ix1 - ix0 > eps)
        return {Point(ix0, iy0), Point(ix1, iy0), ix1 - ix0};
    return {};
}

/// Builds a floor of rectangles and the doorways between them; finally makes the polygons
/// conforming (a vertex wherever another region's corner lies on an edge) so that the editor can
/// move shared corners together.
class FloorBuilder final
{
public:
    explicit FloorBuilder(Home &home) : m_home(home) {}

    /// The level the next rooms and doors are on (SPEC §14); empty: the only one.
    void onLevel(std::string level) { m_level = std::move(level); }

    void room(const std::string &id, const std::string &name, const std::string &classId, Rect r)
    {
        Region region;
        region.id = id;
        region.name = name;
        region.classId = classId;
        region.level = m_level;
        m_home.regions.push_back(std::move(region));
        m_rects.push_back(r);
    }

    /// A door of `width` centred on the shared edge of a and b (the whole edge if width ≤ 0:
    /// an open boundary, as between corridor segments).
    void door(const std::string &a, const std::string &b, Real width)
    {
        const SharedEdge e = sharedEdge(rect(a), rect(b));
        if (e.length <= 0)
            return; // a layout bug; validation of the result reports the room as unreachable
        const Real w = width <= 0 ? e.length : std::min(width, e.length);
        const Real cx = (e.a.x() + e.b.x()) / 2, cy = (e.a.y() + e.b.y()) / 2;
        const Real ux = (e.b.x() - e.a.x()) / e.length, uy = (e.b.y() - e.a.y()) / e.length;
        Doorway d;
        d.id = (width <= 0 ? "open-" : "door-") + a + "-" + b;
        d.between[0] = a;
        d.between[1] = b;
        d.a = Point(snap(cx - ux * w / 2), snap(cy - uy * w / 2));
        d.b = Point(snap(cx + ux * w / 2), snap(cy + uy * w / 2));
        d.level = m_level;
        m_home.doorways.push_back(std::move(d));
    }

    /// A door from room to whichever of the candidates shares the longest edge with it.
    void doorToNearest(const std::string &room, const std::vector<std::string> &candidates, Real width)
    {
        const std::string *best = nullptr;
        Real bestLength = 0;
        for (const std::string &c : candidates) {
            const Real len = sharedEdge(rect(room), rect(c)).length;
            if (len > bestLength + 1e-9) {
                bestLength = len;
                best = &c;
            }
        }
        if (best)
            door(room, *best, width);
    }

    const Rect &rect(const std::string &id) const
    {
        return m_rects[static_cast<size_t>(m_home.regionIndex(id))];
    }

    void finish()
    {
        for (size_t i = 0; i < m_rects.size(); ++i)
            m_home.regions[i].polygon = conformingPolygon(i);
    }

private:
    /// The rectangle's ring with the corners of touching rectangles inserted on its edges.
    Polygon conformingPolygon(size_t i) const
    {
        const Rect &r = m_rects[i];
        const Point corners[4] = {Point(r.x0, r.y0), Point(r.x1, r.y0), Point(r.x1, r.y1), Point(r.x0, r.y1)};
        Polygon poly;
        for (int e = 0; e < 4; ++e) {
            const Point &p = corners[e];
            const Point &q = corners[(e + 1) % 4];
            poly.outer().push_back(Point(snap(p.x()), snap(p.y())));
            for (const Point &v : cornersOnEdge(i, p, q))
                poly.outer().push_back(Point(snap(v.x()), snap(v.y())));
        }
        boost::geometry::correct(poly);
        return poly;
    }

    /// Other rectangles' corners strictly inside the edge p→q, ordered from p to q.
    std::vector<Point> cornersOnEdge(size_t self, const Point &p, const Point &q) const
    {
        constexpr Real eps = 1e-9;
        const bool horizontal = std::abs(p.y() - q.y()) < eps;
        const Real lo = horizontal ? std::min(p.x(), q.x()) : std::min(p.y(), q.y());
        const Real hi = horizontal ? std::max(p.x(), q.x()) : std::max(p.y(), q.y());
        const Real line = horizontal ? p.y() : p.x();
        std::vector<Real> at;
        for (size_t j = 0; j < m_rects.size(); ++j) {
            if (j == self || m_home.regions[j].level != m_home.regions[self].level)
                continue; // only this level's rooms share walls with it
            const Rect &o = m_rects[j];
            const Real xs[2] = {o.x0, o.x1}, ys[2] = {o.y0, o.y1};
            for (Real x : xs)
                for (Real y : ys) {
                    const Real along = horizontal ? x : y;
                    const Real across = horizontal ? y : x;
                    if (std::abs(across - line) < eps && along > lo + eps && along < hi - eps)
                        at.push_back(along);
                }
        }
        std::sort(at.begin(), at.end());
        at.erase(std::unique(at.begin(), at.end(), [](Real a, Real b) { return std::abs(a - b) < eps; }),
                 at.end());
        const bool forward = horizontal ? q.x() > p.x() : q.y() > p.y();
        if (!forward)
            std::reverse(at.begin(), at.end());
        std::vector<Point> points;
        for (Real v : at)
            points.push_back(horizontal ? Point(v, line) : Point(line, v));
        return points;
    }

    Home &m_home;
    std::vector<Rect> m_rects;
    std::string m_level;
};

/// Splits n rooms along a corridor into runs of at most 3, as evenly as possible (10 → 3,3,2,2),
/// so that corridor segments are 7–10.5 m long: long enough to matter, short enough that "the
/// resident is in corridor c" still says where.
std::vector<int> corridorRuns(int n)
{
    const int groups = std::max(1, (n + 2) / 3);
    std::vector<int> runs(static_cast<size_t>(groups), n / groups);
    for (int i = 0; i < n % groups; ++i)
        ++runs[static_cast<size_t>(i)];
    return runs;
}

void setCommonParameters(Home &home)
{
    home.classes = defaultRoomClasses();
    home.ownRoomWeight = 0.4;
    home.robotStartRegion = "games";
    home.params = Parameters{};
    // musb-belief's τ: how long a resident stays in a room she chose for her spare time. Twenty
    // minutes is what the simulated residents do (SPEC §7 leaves it open; ResidentBehaviour), and
    // what people in a lounge or their own room do; SPEC §13's default of 10 stays for a home that
    // says nothing. Over twenty seeds on both homes, 20 found 0.04–0.32 points more (docs/experiments.md).
    home.params.dwellMinutes = 20;
}

void addResidents(Home &home, std::uint64_t seed)
{
    ScheduleGeneratorOptions options;
    options.seed = seed;
    home.residents = generateSchedules(home, options);
}

// ---- The default home (paper Fig. 1) -------------------------------------------------------
//
// West to east: garden (outdoor) | dining hall | games room (north) and TV room (south) on either
// side of the lobby corridor c01 | the main wing (corridor c02–c04, private rooms on both sides,
// nurse station and a shower room among them) | at its east end the north wing (c05–c07) with
// the family visit room, a shower room and private rooms on both sides: an L.

constexpr Real kWingSouth = 0;    ///< y of the main wing's south wall
constexpr Real kDepth = 5;        ///< private room depth
constexpr Real kCorrY0 = kWingSouth + kDepth;
constexpr Real kCorrY1 = kCorrY0 + kCorridorWidth;
constexpr Real kNorthX0 = 8 * kRoomWidth; ///< west wall of the north wing's corridor (x = 28)
constexpr Real kNorthX1 = kNorthX0 + kCorridorWidth;

void defaultCommonRooms(FloorBuilder &b)
{
    b.room("garden", "Garden", "garden", {-35, kCorrY0 + 1.2 - 6, -20, kCorrY0 + 1.2 + 6});
    b.room("dining", "Dining hall", "dining", {-20, kCorrY0 + 1.2 - 5, -8, kCorrY0 + 1.2 + 5});
    b.room("games", "Games room", "common", {-8, kCorrY1, 0, kCorrY1 + 7});
    b.room("tv", "TV room", "common", {-8, kCorrY0 - 7, 0, kCorrY0});
    b.room("c01", "Lobby corridor", "corridor", {-8, kCorrY0, 0, kCorrY1});
}

void defaultMainWing(FloorBuilder &b)
{
    const Real cuts[4] = {0, 3 * kRoomWidth, 6 * kRoomWidth, kNorthX1};
    for (int s = 0; s < 3; ++s)
        b.room(numbered("c", s + 2, 2), "Main wing corridor " + std::to_string(s + 1), "corridor",
               {cuts[s], kCorrY0, cuts[s + 1], kCorrY1});
    for (int i = 0; i < 8; ++i) // north side, west to east
        b.room(numbered("p", i + 1, 2), "Room " + std::to_string(i + 1), "private",
               {i * kRoomWidth, kCorrY1, (i + 1) * kRoomWidth, kCorrY1 + kDepth});
    const auto south = [&](const std::string &id, const std::string &name, const std::string &cls,
                           int slot, int slots) {
        b.room(id, name, cls, {slot * kRoomWidth, kWingSouth, (slot + slots) * kRoomWidth, kCorrY0});
    };
    south("p09", "Room 9", "private", 0, 1);
    south("p10", "Room 10", "private", 1, 1);
    south("nurse", "Nurse station", "nurse", 2, 2);
    south("shower-1", "Shower room 1", "shower", 4, 1);
    for (int i = 0; i < 3; ++i)
        south(numbered("p", 11 + i, 2), "Room " + std::to_string(11 + i), "private", 5 + i, 1);
}

void defaultNorthWing(FloorBuilder &b)
{
    const Real cuts[4] = {kCorrY1, kCorrY1 + 3 * kRoomWidth, kCorrY1 + 6 * kRoomWidth, kCorrY1 + 8 * kRoomWidth};
    for (int s = 0; s < 3; ++s)
        b.room(numbered("c", s + 5, 2), "North wing corridor " + std::to_string(s + 1), "corridor",
               {kNorthX0, cuts[s], kNorthX1, cuts[s + 1]});
    // East side, south to north: p14–p17, shower room 2, p18–p20.
    int number = 14;
    for (int slot = 0; slot < 8; ++slot) {
        const Rect r{kNorthX1, kCorrY1 + slot * kRoomWidth, kNorthX1 + kDepth, kCorrY1 + (slot + 1) * kRoomWidth};
        if (slot == 4)
            b.room("shower-2", "Shower room 2", "shower", r);
        else {
            b.room(numbered("p", number, 2), "Room " + std::to_string(number), "private", r);
            ++number;
        }
    }
    // West side, above the main wing's north rooms: family visit room, then p21–p25.
    const Real west0 = kCorrY1 + kDepth; // y = 12.4
    const Real firstRoom = kCorrY1 + 3 * kRoomWidth; // y = 17.9: the visit room takes the rest
    b.room("visit", "Family visit room", "visit", {kNorthX0 - kDepth, west0, kNorthX0, firstRoom});
    for (int i = 0; i < 5; ++i)
        b.room(numbered("p", 21 + i, 2), "Room " + std::to_string(21 + i), "private",
               {kNorthX0 - kDepth, firstRoom + i * kRoomWidth, kNorthX0, firstRoom + (i + 1) * kRoomWidth});
}

void defaultDoorways(FloorBuilder &b, const Home &home)
{
    b.door("garden", "dining", kGardenDoor);
    b.door("dining", "c01", 0);
    b.door("games", "c01", kDoubleDoor);
    b.door("tv", "c01", kDoubleDoor);
    const std::vector<std::string> corridors{"c01", "c02", "c03", "c04", "c05", "c06", "c07"};
    for (size_t i = 0; i + 1 < corridors.size(); ++i)
        b.door(corridors[i], corridors[i + 1], 0);
    const std::vector<std::string> wingCorridors(corridors.begin() + 1, corridors.end());
    for (const Region &r : home.regions) {
        if (r.classId == "corridor" || r.classId == "common" || r.classId == "dining" || r.classId == "garden")
            continue;
        b.doorToNearest(r.id, wingCorridors, r.classId == "private" ? kPrivateDoor : kWideDoor);
    }
}

// ---- Synthetic homes -----------------------------------------------------------------------

constexpr int kRoomsPerSide = 10;
constexpr Real kSynthDepth = 4.8;
constexpr Real kWingPitch = 2 * kSynthDepth + kCorridorWidth; // 12 m
constexpr Real kWingLength = kRoomsPerSide * kRoomWidth;      // 35 m
constexpr Real kColumnWidth = kCorridorWidth + kWingLength;   // spine + wing

/// One wing: corridor segments along y = base + depth … + corridor width, rooms on both sides.
struct WingPlan final
{
    Real x0 = 0;
    Real base = 0;
    int rooms = 0;
};

class SyntheticLayout final
{
public:
    SyntheticLayout(FloorBuilder &builder, int rooms) : m_b(builder), m_total(rooms) {}

    void build()
    {
        const int wings = (m_total + 2 * kRoomsPerSide - 1) / (2 * kRoomsPerSide);
        // Roughly square: columns of wings of height kWingPitch, width kColumnWidth.
        const int perColumn = std::max(1, static_cast<int>(std::lround(
                                               std::sqrt(wings * kColumnWidth / kWingPitch))));
        const int columns = (wings + perColumn - 1) / perColumn;
        // The main corridor: four segments per column, so that each spine meets exactly one of
        // them; at least 45 m long so that the common block fits beside it.
        m_segments = 4 * columns;
        m_width = columns * kColumnWidth;
        if (m_width < 45) {
            m_width = 45;
            m_segments = 5;
        }
        mainCorridor();
        commonBlock();
        int left = m_total;
        for (int c = 0; c < columns; ++c) {
            const int inColumn = std::min(perColumn, wings - c * perColumn);
            spine(c, inColumn);
            for (int w = 0; w < inColumn; ++w) {
                const int n = std::min(left, 2 * kRoomsPerSide);
                wing(c, w, WingPlan{c * kColumnWidth + kCorridorWidth, kCorridorWidth + w * kWingPitch, n});
                left -= n;
            }
        }
    }

private:
    std::string nextRoomId() { return numbered("p", ++m_room, std::max(2, digits(m_total))); }
    std::string nextCorridorId()
    {
        return numbered("c", ++m_corridor, 3);
    }

    void mainCorridor()
    {
        const Real len = m_width / m_segments;
        std::string previous;
        for (int s = 0; s < m_segments; ++s) {
            const std::string id = nextCorridorId();
            m_b.room(id, "Main corridor " + std::to_string(s + 1), "corridor",
                     {s * len, 0, (s + 1) * len, kCorridorWidth});
            if (!previous.empty())
                m_b.door(previous, id, 0);
            m_main.push_back(id);
            previous = id;
        }
    }

    void commonBlock()
    {
        m_b.room("dining", "Dining hall", "dining", {0, -10, 12, 0});
        m_b.room("garden", "Garden", "garden", {-15, -12, 0, 0});
        m_b.room("games", "Games room", "common", {12, -7, 20, 0});
        m_b.room("tv", "TV room", "common", {20, -7, 28, 0});
        m_b.room("nurse", "Nurse station", "nurse", {28, -5, 33, 0});
        m_b.room("visit", "Family visit room", "visit", {33, -5, 38.5, 0});
        m_b.room("shower-1", "Shower room", "shower", {38.5, -5, 42, 0});
        m_b.door("garden", "dining", kGardenDoor);
        m_b.doorToNearest("dining", m_main, kDoubleDoor);
        for (const char *id : {"games", "tv"})
            m_b.doorToNearest(id, m_main, kDoubleDoor);
        for (const char *id : {"nurse", "visit", "shower-1"})
            m_b.doorToNearest(id, m_main, kWideDoor);
    }

    /// The spine of column c: one segment per wing, cut at the tops of the wing corridors.
    void spine(int c, int wings)
    {
        const Real x0 = c * kColumnWidth;
        Real y = kCorridorWidth;
        m_spine.clear();
        for (int w = 0; w < wings; ++w) {
            const Real top = kCorridorWidth + w * kWingPitch + kSynthDepth + kCorridorWidth;
            const std::string id = nextCorridorId();
            m_b.room(id, "Spine " + std::to_string(c + 1) + " corridor " + std::to_string(w + 1),
                     "corridor", {x0, y, x0 + kCorridorWidth, top});
            if (m_spine.empty())
                m_b.doorToNearest(id, m_main, 0);
            else
                m_b.door(m_spine.back(), id, 0);
            m_spine.push_back(id);
            y = top;
        }
    }

    void wing(int c, int w, const WingPlan &plan)
    {
        const Real cy0 = plan.base + kSynthDepth, cy1 = cy0 + kCorridorWidth;
        const int north = std::min(plan.rooms, kRoomsPerSide);
        const int south = plan.rooms - north;
        const std::string label = "Wing " + std::to_string(c + 1) + "." + std::to_string(w + 1);
        int slot = 0, segment = 0;
        std::string previous = m_spine[static_cast<size_t>(w)];
        for (int run : corridorRuns(kRoomsPerSide)) {
            const std::string id = nextCorridorId();
            m_b.room(id, label + " corridor " + std::to_string(++segment), "corridor",
                     {plan.x0 + slot * kRoomWidth, cy0, plan.x0 + (slot + run) * kRoomWidth, cy1});
            m_b.door(previous, id, 0);
            for (int k = slot; k < slot + run; ++k) {
                if (k < north)
                    addRoom(id, {plan.x0 + k * kRoomWidth, cy1, plan.x0 + (k + 1) * kRoomWidth, cy1 + kSynthDepth});
                if (k < south)
                    addRoom(id, {plan.x0 + k * kRoomWidth, plan.base, plan.x0 + (k + 1) * kRoomWidth, cy0});
            }
            previous = id;
            slot += run;
        }
    }

    void addRoom(const std::string &corridor, const Rect &r)
    {
        const std::string id = nextRoomId();
        m_b.room(id, "Room " + std::to_string(m_room), "private", r);
        m_b.door(id, corridor, kPrivateDoor);
    }

    FloorBuilder &m_b;
    int m_total = 0;
    int m_room = 0;
    int m_corridor = 0;
    Real m_width = 0;
    int m_segments = 1;
    std::vector<std::string> m_main;
    std::vector<std::string> m_spine;
};

// ---- A care home on several floors (SPEC §14) -----------------------------------------------
//
// Every floor is a corridor along x (y 5–7.4) of seven segments, rooms 3.5 m wide on both sides,
// and a lift lobby at each end of the south side (lift A west, lift B east), stacked so that the
// lifts' doors are one above the other; the stairs land in the middle corridor segment. Ground
// floor: dining hall, chapel, games and TV rooms north; nurse station, family visit room, a
// shower room, the entrance hall with the garden beyond, and the therapy room south. Above: 20
// private rooms a floor, a lounge, a tea kitchen and a shower room.

constexpr Real kBuildingLength = 45.5;
constexpr int kBuildingSegments = 7;
constexpr Real kBuildingCorrY0 = 5;
constexpr Real kBuildingCorrY1 = kBuildingCorrY0 + kCorridorWidth;
constexpr Real kBuildingDepth = 5;

/// "c1-04": a per-floor id (n = 0: "lobby-a1").
std::string floorId(const std::string &prefix, int level, int n)
{
    return n == 0 ? prefix + std::to_string(level) : prefix + std::to_string(level) + "-" + numbered("", n, 2);
}

void buildingCorridor(FloorBuilder &b, int level, std::vector<std::string> &segments)
{
    const Real len = kBuildingLength / kBuildingSegments;
    for (int s = 0; s < kBuildingSegments; ++s) {
        segments.push_back(floorId("c", level, s + 1));
        b.room(segments.back(), "Corridor " + std::to_string(level) + "." + std::to_string(s + 1), "corridor",
               {s * len, kBuildingCorrY0, (s + 1) * len, kBuildingCorrY1});
        if (s > 0)
            b.door(segments[segments.size() - 2], segments.back(), 0);
    }
}

void buildingLobbies(FloorBuilder &b, int level, const std::vector<std::string> &corridor)
{
    b.room(floorId("lobby-a", level, 0), "Lift lobby A", "corridor", {0, 0, kRoomWidth, kBuildingCorrY0});
    b.room(floorId("lobby-b", level, 0), "Lift lobby B", "corridor",
           {kBuildingLength - kRoomWidth, 0, kBuildingLength, kBuildingCorrY0});
    b.doorToNearest(floorId("lobby-a", level, 0), corridor, kDoubleDoor);
    b.doorToNearest(floorId("lobby-b", level, 0), corridor, kDoubleDoor);
}

void buildingGroundFloor(FloorBuilder &b)
{
    std::vector<std::string> corridor;
    buildingCorridor(b, 0, corridor);
    buildingLobbies(b, 0, corridor);
    const Real n = kBuildingCorrY1;
    b.room("dining", "Dining hall", "dining", {0, n, 14, n + 10});
    b.room("chapel", "Chapel", "common", {14, n, 24.5, n + 7});
    b.room("games", "Games room", "common", {24.5, n, 35, n + 7});
    b.room("tv", "TV room", "common", {35, n, kBuildingLength, n + 7});
    b.room("nurse", "Nurse station", "nurse", {3.5, 0, 9, kBuildingCorrY0});
    b.room("visit", "Family visit room", "visit", {9, 0, 14.5, kBuildingCorrY0});
    b.room("shower-0", "Shower room", "shower", {14.5, 0, 18, kBuildingCorrY0});
    b.room("hall", "Entrance hall", "common", {18, 0, 28, kBuildingCorrY0});
    b.room("therapy", "Therapy room", "common", {28, 0, 42, kBuildingCorrY0});
    b.room("garden", "Garden", "garden", {18, -12, 38, 0});
    b.doorToNearest("dining", corridor, kDoubleDoor);
    for (const char *id : {"chapel", "games", "tv", "hall", "therapy"})
        b.doorToNearest(id, corridor, kDoubleDoor);
    for (const char *id : {"nurse", "visit", "shower-0"})
        b.doorToNearest(id, corridor, kWideDoor);
    b.door("hall", "garden", kGardenDoor);
}

void buildingUpperFloor(FloorBuilder &b, int level, int &room)
{
    std::vector<std::string> corridor;
    buildingCorridor(b, level, corridor);
    buildingLobbies(b, level, corridor);
    const auto privateRoom = [&](Rect r) {
        const std::string id = numbered("p", ++room, 2);
        b.room(id, "Room " + std::to_string(level) + numbered("", room, 2), "private", r);
        b.doorToNearest(id, corridor, kPrivateDoor);
    };
    const Real n = kBuildingCorrY1;
    for (int slot = 0; slot < 13; ++slot) { // north: a lounge over slots 5–6, private rooms else
        if (slot == 5) {
            const std::string lounge = floorId("lounge", level, 0);
            b.room(lounge, "Lounge", "common", {5 * kRoomWidth, n, 7 * kRoomWidth, n + kBuildingDepth});
            b.doorToNearest(lounge, corridor, kDoubleDoor);
        }
        if (slot == 5 || slot == 6)
            continue;
        privateRoom({slot * kRoomWidth, n, (slot + 1) * kRoomWidth, n + kBuildingDepth});
    }
    const std::string shower = floorId("shower-", level, 0);
    b.room(shower, "Shower room", "shower", {kRoomWidth, 0, 2 * kRoomWidth, kBuildingCorrY0});
    b.doorToNearest(shower, corridor, kWideDoor);
    for (int slot = 2; slot < 11; ++slot) // south: nine private rooms, then the tea kitchen
        privateRoom({slot * kRoomWidth, 0, (slot + 1) * kRoomWidth, kBuildingCorrY0});
    const std::string kitchen = floorId("kitchen", level, 0);
    b.room(kitchen, "Tea kitchen", "common", {11 * kRoomWidth, 0, 12 * kRoomWidth, kBuildingCorrY0});
    b.doorToNearest(kitchen, corridor, kWideDoor);
}

} // namespace

std::vector<RoomClass> defaultRoomClasses()
{
    // Table 1: common rooms 0.35, corridors 0.05, own room 0.4 (own_room_weight), and the other
    // classes together 0.2, split equally over the six of them (other private rooms included).
    const Real other = 0.2 / 6;
    return {
        {"common", "Common room", 0.35, false, "#f4a261"},
        {"corridor", "Corridor", 0.05, false, "#d9d9d9"},
        {"private", "Private room", other, true, "#8ecae6"},
        {"dining", "Dining hall", other, false, "#e9c46a"},
        {"garden", "Garden", other, false, "#90be6d"},
        {"nurse", "Nurse station", other, false, "#e76f51"},
        {"visit", "Family visit room", other, false, "#b5838d"},
        {"shower", "Shower room", other, false, "#4ea8de"},
    };
}

Home generateDefaultHome(std::uint64_t seed)
{
    Home home;
    home.name = "Default home (paper Fig. 1)";
    setCommonParameters(home);
    FloorBuilder b(home);
    defaultCommonRooms(b);
    defaultMainWing(b);
    defaultNorthWing(b);
    defaultDoorways(b, home);
    b.finish();
    addResidents(home, seed);
    return home;
}

Home generateSyntheticHome(int rooms, std::uint64_t seed)
{
    Home home;
    rooms = std::max(1, rooms);
    home.name = "Synthetic home, " + std::to_string(rooms) + " rooms";
    setCommonParameters(home);
    FloorBuilder b(home);
    SyntheticLayout(b, rooms).build();
    b.finish();
    addResidents(home, seed);
    return home;
}

Home generateBuildingHome(int floors, std::uint64_t seed)
{
    floors = std::clamp(floors, 2, 5);
    Home home;
    home.name = "Care home on " + std::to_string(floors) + " floors";
    setCommonParameters(home);
    home.robotStartRegion = "hall";
    const char *names[] = {"Ground floor", "First floor", "Second floor", "Third floor", "Fourth floor"};
    FloorBuilder b(home);
    int room = 0;
    for (int level = 0; level < floors; ++level) {
        const std::string id = "L" + std::to_string(level);
        home.levels.push_back({id, names[level], snap(3.2 * level), {}});
        b.onLevel(id);
        if (level == 0)
            buildingGroundFloor(b);
        else
            buildingUpperFloor(b, level, room);
    }
    b.finish();
    // The lifts' doors on the lobbies' south walls, one above the other; the stairs' ends in the
    // middle corridor segment, a flight between each two floors.
    const std::tuple<const char *, const char *, Real, const char *> lifts[] = {
        {"lift-a", "Lift A", kRoomWidth / 2, "lobby-a"}, {"lift-b", "Lift B", kBuildingLength - kRoomWidth / 2, "lobby-b"}};
    for (const auto &[id, name, x, lobby] : lifts) {
        Connector lift;
        lift.id = id;
        lift.name = name;
        for (int level = 0; level < floors; ++level)
            lift.stops.push_back({home.levels[static_cast<size_t>(level)].id, floorId(lobby, level, 0), Point(snap(x), 0)});
        home.connectors.push_back(std::move(lift));
    }
    home.connectors[1].outOfService = {{10 * 3600, 11 * 3600}}; // lift B's daily service hour
    const Real stairsX = snap(3.5 * kBuildingLength / kBuildingSegments);
    for (int level = 0; level + 1 < floors; ++level) {
        Connector stairs;
        stairs.id = "stairs-" + std::to_string(level + 1);
        stairs.name = "Stairs, flight " + std::to_string(level + 1);
        stairs.kind = Connector::Kind::Stairs;
        const auto &below = home.levels[static_cast<size_t>(level)];
        const auto &above = home.levels[static_cast<size_t>(level) + 1];
        stairs.stops = {{below.id, floorId("c", level, 4), Point(stairsX, kBuildingCorrY0)},
                        {above.id, floorId("c", level + 1, 4), Point(stairsX, kBuildingCorrY0)}};
        home.connectors.push_back(std::move(stairs));
    }
    addResidents(home, seed);
    // Every third resident uses a wheelchair or a walker: lifts only.
    for (size_t i = 2; i < home.residents.size(); i += 3)
        home.residents[i].stairs = false;
    return home;
}

} // namespace musb
