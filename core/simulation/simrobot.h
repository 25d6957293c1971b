#pragma once
// The simulated robot of SPEC §7 as one part: where it is and what it does — rest, a local search,
// drives, going to a region or to a point, the stop with a found resident — advanced tick by
// tick. Simulator::run gives it a Strategy's commands, the live robot of `musb robot-sim` the
// orders it received; both move it by the same rules.

#include "planning/pathfollower.h"
#include "simulation/simrandom.h"
#include "simulation/strategy.h"
#include "model/types.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace musb {

class SimWorld;

/// One action the robot performed (drives one by one).
struct SimAction final
{
    enum class Kind { Rest, Search, Drive, Interact };
    Kind kind = Kind::Rest;
    Seconds start = 0;
    Seconds end = 0;
    RegionIndex region = -1; ///< where it started
    RegionIndex to = -1;     ///< drives only
    bool completed = true;   ///< false if cut short (found someone, barred region, deadline)
};

/// The robot entering a region.
struct SimVisit final
{
    RegionIndex region = -1;
    Seconds time = 0;
};

/// The robot: its place, the activity under way, and the record of what it did.
class SimRobot final
{
public:
    /// Who tells the robot what to do whenever it is idle.
    class Commander
    {
    public:
        virtual ~Commander() = default;
        /// The robot is idle at `now`: start something on it, or return false to let it stand
        /// still for the rest of the tick. (Starting nothing and returning true asks again.)
        virtual bool next(SimRobot &robot, Seconds now) = 0;
    };

    /// The robot at rep(region), idle; its local searches draw from its own stream of seed.
    SimRobot(const SimWorld &world, RegionIndex region, std::uint64_t seed, bool recordPath);
    SimRobot(const SimRobot &) = delete;
    SimRobot &operator=(const SimRobot &) = delete;

    /// Starts a strategy's command; a search lasts A · search_seconds_per_m2. Returns false if it
    /// cannot be done (a rest of no time, a search where barred, no route).
    bool start(const RobotCommand &command, Seconds now);
    /// A local search (random walk) of the current region for `duration`.
    bool search(Seconds now, Seconds duration);
    /// A search of the current region along its sweep (RoomSweep at sensing-range spacing) from
    /// where the robot stands; it lasts as long as the drive does, or atMost if that is shorter.
    bool sweep(Seconds now, Seconds atMost = std::numeric_limits<Seconds>::infinity());
    /// Drives to the region holding `target` (the current one if it holds it), then to the point.
    bool goToPoint(const Point &target, Seconds now);
    /// Ends the activity under way (cut short).
    void halt(Seconds now);
    /// A lift's cabin (robot-sim's, SPEC §14) takes the robot aboard: it stops and sees nobody
    /// until the cabin sets it down at p, the lift's door in region, on that region's level.
    void board(Seconds now);
    void alight(RegionIndex region, const Point &p, Seconds now);
    bool aboard() const { return m_aboard; }

    /// Stops for a found resident at t for `duration`; unless `resume`, the interrupted activity
    /// ends when the stop does.
    void interact(Seconds t, Seconds duration, bool resume);

    /// Moves on from t for `budget` seconds, asking the commander whenever idle.
    void advance(Seconds t, Seconds budget, Commander &commander);
    /// Appends the position to the path, if it is recorded (once a tick).
    void record();

    bool idle() const { return m_activity == Activity::Idle; }
    const Point &position() const { return m_position; }
    RegionIndex region() const { return m_region; }
    /// The level it is on, or −1 while it rides a lift (it sees nobody then, SPEC §14).
    int sensingLevel() const;
    /// The heading of its last move (radians, 0 along +x).
    Real yaw() const;

    const std::vector<SimAction> &actions() const { return m_actions; }
    const std::vector<SimVisit> &visits() const { return m_visits; }
    std::vector<SimAction> takeActions() { return std::move(m_actions); }
    std::vector<SimVisit> takeVisits() { return std::move(m_visits); }
    std::vector<Point> takePath() { return std::move(m_path); }

private:
    enum class Activity { Idle, Rest, Search, Drive };

    bool goTo(RegionIndex target, Seconds now);
    /// One drive to the neighbour `to`; stopInside: it ends as the robot crosses into `to` (Enter).
    bool startDrive(RegionIndex to, Seconds now, bool stopInside = false);
    void startApproach(Seconds now);
    void finishActivity(Seconds now, bool completed);
    void newSearchLeg();
    void moveTo(const Point &p);
    Seconds stepActivity(Seconds now, Seconds budget);
    Seconds stepSearch(Seconds now, Seconds budget);
    Seconds stepDrive(Seconds now, Seconds budget);

    const SimWorld *m_world;
    SimRandom m_random; ///< the local searches
    bool m_recordPath;

    Point m_position;
    Point m_heading{1, 0}; ///< the last move's direction
    RegionIndex m_region = -1;
    bool m_stopInside = false; ///< the drive under way ends at its crossing (Enter)
    bool m_sweeping = false; ///< the search under way follows a sweep, not a random walk
    bool m_aboard = false;   ///< in a lift's cabin that robot-sim moves
    Activity m_activity = Activity::Idle;
    Seconds m_activityEnd = 0;
    PathFollower m_follower;
    std::vector<RegionIndex> m_hops; ///< the rest of a GoTo, after the drive under way
    std::optional<Point> m_point;    ///< a point to go to once the drives are done
    size_t m_action = 0;             ///< index in m_actions of the activity under way
    Seconds m_interactUntil = 0;
    bool m_resume = true;

    std::vector<SimAction> m_actions;
    std::vector<SimVisit> m_visits;
    std::vector<Point> m_path;
};

} // namespace musb
