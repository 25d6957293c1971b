#pragma once
// The home as plain data: levels, floor, connectors, room classes, residents with schedules,
// parameters (SPEC §2–§4, §14).
// The document layer fills it from a home file or the database; validate() checks it once, after
// which the planners and the simulator trust it.

#include "model/date.h"
#include "model/types.h"

#include <optional>
#include <string>
#include <vector>

namespace musb {

/// A half-open time window [start, end) in seconds since midnight.
struct TimeWindow final
{
    Seconds start = 0;
    Seconds end = 0;
    bool contains(Seconds t) const { return t >= start && t < end; }
};

/// A room class with its spare-time weight p_C (Eq. 8–9, Table 1).
struct RoomClass final
{
    std::string id;
    std::string name;
    Real spareTimeWeight = 0;
    bool isPrivate = false;
    std::string color; ///< "#rrggbb" or empty (the editor picks one)
};

/// A storey of the building (SPEC §14): its own planar map frame, ordered bottom to top.
struct Level final
{
    std::string id;
    std::string name;
    Real elevation = 0;
    std::string map; ///< that level's nav2 map.yaml, relative to the home file (may be empty)
};

/// One stop of a lift or a staircase: the region it opens into and its door, in that level's frame.
struct ConnectorStop final
{
    std::string level;
    std::string region;
    Point door{0, 0};
};

/// A lift or a staircase joining regions of different levels (SPEC §14).
struct Connector final
{
    enum class Kind { Lift, Stairs };
    std::string id;
    std::string name;
    Kind kind = Kind::Lift;
    std::vector<ConnectorStop> stops;
    Real rideSecondsPerLevel = 5; ///< lifts: travel per level passed
    Real doorSeconds = 8;         ///< lifts: opening or closing, counted at both ends
    Real meanWaitSeconds = 40;    ///< lifts: mean wait for the cabin (exponential in simulation)
    bool robotAllowed = true;     ///< lifts: the robot may ride it (stairs: never)
    std::vector<TimeWindow> outOfService; ///< lifts: times nobody rides it
    Real seconds = 45;            ///< stairs: per flight

    bool isLift() const { return kind == Kind::Lift; }
    bool outOfServiceAt(Seconds t) const;
    /// The expected time from stop level `fromLevel` to `toLevel` (level indices, bottom = 0):
    /// a lift's mean_wait + door + ride·|i − j| + door, a staircase's seconds per flight.
    Real expectedSeconds(int fromLevel, int toLevel) const;
    /// That time without the wait: what is certain once the cabin is there.
    Real fixedSeconds(int fromLevel, int toLevel) const;
};

/// A simple polygon of the floor with one room class (SPEC §3).
struct Region final
{
    std::string id;
    std::string name;
    std::string classId;
    Polygon polygon; ///< normalised: counter-clockwise, closed
    bool robotAllowed = true;
    std::vector<TimeWindow> robotQuiet; ///< times the robot may not enter, rest or search here
    std::string level; ///< the level's id; empty: the first level
};

/// A crossable segment on the shared boundary of two regions (SPEC §3).
struct Doorway final
{
    std::string id;
    std::string between[2];
    Point a;
    Point b;
    bool closed = false; ///< the robot may not pass; residents may
    std::string level; ///< the level's id; empty: the first level
};

/// One schedule item: an appointment with start < end inside the day (SPEC §4).
struct ScheduleItem final
{
    Seconds start = 0;
    Seconds end = 0;
    std::string region;
    bool available = true;
    std::string title;
    std::vector<Weekday> days;  ///< recurs on these weekdays; empty = daily (unless date is set)
    std::optional<Date> date;   ///< that day only

    bool appliesOn(const Date &d) const;
};

/// An absence, dates inclusive.
struct Absence final
{
    Date from;
    Date to;
    std::string reason;
};

struct Resident final
{
    std::string id;
    std::string name;
    std::string room; ///< id of a region of the private class
    Real speed = 0.15;
    std::vector<ScheduleItem> schedule;
    std::vector<Absence> absent;
    bool stairs = true; ///< takes the stairs (false: lifts only)

    bool isAbsentOn(const Date &d) const;
    /// The items that apply on d, sorted by start.
    std::vector<ScheduleItem> itemsOn(const Date &d) const;
};

/// The defaults of SPEC §2, each overridable by musb.parameters / musb.robot.
struct Parameters final
{
    Seconds dt = 10;            ///< planner step Δt
    Seconds analyzerDt = 30;    ///< schedule analyzer grid
    Seconds learnedSlot = 300;  ///< learned-behaviour slot
    Real pA = 0.9;              ///< p_a = 1 − p_miss
    Real a = 0.7;               ///< rest attractivity factor
    Real b = 0.9;               ///< drive attractivity factor
    Real gamma = 0.99;
    Real alpha = 0.1;           ///< learning rate of Eq. 6
    int cooldown = 4;           ///< h of Eq. 20: search this many others before repeating
    Real searchSecondsPerM2 = 1;
    Real robotSpeed = 0.6;
    Real sensingRange = 1.8;
    bool hDrives = true;        ///< this project's reading of h for drives (SPEC §6)
    Real searchDetectProb = 0.9; ///< musb-belief's q: a whole search's chance to see who is there (SPEC §13)
    Real dwellMinutes = 10;      ///< musb-belief's τ: a sighting's dwell, and the relaxation to the prior (SPEC §13)
    int learnedMinDays = 3;      ///< a weekday's own L_l once that weekday was learned this often (SPEC §15)
};

/// A whole home: what a home file or a database row holds, minus unknown members.
struct Home final
{
    std::string name;
    std::vector<RoomClass> classes;
    Real ownRoomWeight = 0.4;
    std::string robotStartRegion;
    Parameters params;
    /// Empty: one level, L0, as a file without musb.levels has (SPEC §14).
    std::vector<Level> levels;
    std::vector<Region> regions;
    std::vector<Doorway> doorways;
    std::vector<Connector> connectors;
    std::vector<Resident> residents;

    /// The id of the first level ("L0" when the home names none).
    std::string firstLevelId() const;
    int levelCount() const { return levels.empty() ? 1 : static_cast<int>(levels.size()); }
    bool isMultiLevel() const { return levels.size() > 1 || !connectors.empty(); }
    /// The index of a level id (an empty id is the first level), -1 if unknown.
    int levelIndex(const std::string &id) const;
    /// The level's display name: its name, else its id.
    std::string levelName(int index) const;
    const Connector *findConnector(const std::string &id) const;

    const Region *findRegion(const std::string &id) const;
    const RoomClass *findClass(const std::string &id) const;
    const Resident *findResident(const std::string &id) const;
    int regionIndex(const std::string &id) const;   ///< -1 if unknown
    int residentIndex(const std::string &id) const; ///< -1 if unknown
};

/// Who saw a resident: the robot's camera, or staff in passing (SPEC §15). Both count alike.
enum class DetectionSource { Robot, Staff };

/// "robot" or "staff", as files, the database and the command line spell it.
const char *detectionSourceName(DetectionSource source);
/// The source a name spells, nullopt for any other text.
std::optional<DetectionSource> parseDetectionSource(const std::string &name);

/// A detection of a resident in a region at a time of the query's date (SPEC §4, §15).
struct Detection final
{
    std::string resident;
    std::string region;
    Seconds time = 0;
    DetectionSource source = DetectionSource::Robot;

    bool operator==(const Detection &) const = default;
};

/// A search of a region by the robot from start to end of a day (SPEC §15): whom it did not see
/// there was elsewhere then, which the night learns from.
struct RegionSearch final
{
    std::string region;
    Seconds start = 0;
    Seconds end = 0;

    bool operator==(const RegionSearch &) const = default;
};

/// Whom to find, in this order, between start and deadline, from a region (SPEC §4).
struct Query final
{
    std::vector<std::string> find;
    Seconds start = 0;
    Seconds deadline = 0;
    std::string from; ///< empty: the home's robot.start_region
    Date date;
    std::vector<Detection> seen;
};

} // namespace musb
