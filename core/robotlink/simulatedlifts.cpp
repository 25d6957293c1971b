#include "simulatedlifts.h"

#include "model/floor.h"
#include "model/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb::robot {

namespace {

constexpr Seconds kNever = std::numeric_limits<Seconds>::infinity();
/// The robot is aboard when the door closes if it stands this close to the lift's door.
constexpr Real kBoardingMetres = 1.0;

} // namespace

std::optional<SimulatedLifts::Fault> parseLiftFault(const QString &name)
{
    using F = SimulatedLifts::Fault;
    static const std::pair<const char *, F> names[] = {
        {"none", F::None}, {"never", F::Never}, {"stale", F::Stale}, {"door", F::Door}, {"map", F::Map}};
    for (const auto &[n, f] : names)
        if (name == QLatin1String(n))
            return f;
    return std::nullopt;
}

SimulatedLifts::SimulatedLifts(const Home &home, const Floor &floor, std::uint64_t seed, Fault fault)
    : m_home(home)
    , m_floor(floor)
    , m_random(seed ^ 0x6c696674ULL) // a stream of its own: the residents' draws stay the simulator's
    , m_fault(fault)
{
    for (size_t c = 0; c < home.connectors.size(); ++c)
        if (home.connectors[c].isLift() && home.connectors[c].stops.size() >= 2)
            m_cabins.push_back({static_cast<int>(c)});
}

int SimulatedLifts::stopOf(const Connector &l, const QString &floorId) const
{
    for (size_t s = 0; s < l.stops.size(); ++s)
        if (QString::fromStdString(l.stops[s].level) == floorId)
            return static_cast<int>(s);
    return -1;
}

bool SimulatedLifts::request(const LiftRequest &r, Seconds now, QString *error)
{
    const auto cabin = std::find_if(m_cabins.begin(), m_cabins.end(),
                                    [&](const Cabin &c) { return QString::fromStdString(lift(c).id) == r.liftName; });
    if (cabin == m_cabins.end()) {
        if (error)
            *error = QStringLiteral("no lift %1 in this home").arg(r.liftName);
        return false;
    }
    Cabin &c = *cabin;
    if (r.requestType == lift::requestEndSession) {
        if (c.session == r.sessionId) {
            c.session.clear();
            if (c.phase == Phase::Open || c.phase == Phase::Coming)
                c.phase = Phase::Idle;
            if (!c.queue.empty()) {
                const auto [session, stop] = c.queue.front();
                c.queue.pop_front();
                grant(c, session, stop, now);
            }
        } else {
            std::erase_if(c.queue, [&](const auto &q) { return q.first == r.sessionId; });
        }
        m_changed = true;
        return true;
    }
    const int stop = stopOf(lift(c), r.destinationFloor);
    if (stop < 0) {
        if (error)
            *error = QStringLiteral("lift %1 does not stop at %2").arg(r.liftName, r.destinationFloor);
        return false;
    }
    if (m_fault == Fault::Stale)
        m_stale = true; // the adapter dies as the first request comes
    if (c.session.isEmpty()) {
        grant(c, r.sessionId, stop, now);
    } else if (c.session == r.sessionId) {
        // The holder asks for a floor: the door closes and the cabin goes (a repeat changes nothing).
        if (stop != c.target && (c.phase == Phase::Open || c.phase == Phase::Idle)) {
            c.target = stop;
            c.phase = Phase::Closing;
            c.until = now + lift(c).doorSeconds;
            m_changed = true;
        }
    } else if (std::none_of(c.queue.begin(), c.queue.end(), [&](const auto &q) { return q.first == r.sessionId; })) {
        c.queue.emplace_back(r.sessionId, stop);
    }
    return true;
}

Seconds SimulatedLifts::serviceResumes(const Connector &l, Seconds t) const
{
    for (bool moved = true; moved;) {
        moved = false;
        for (const TimeWindow &w : l.outOfService)
            if (w.contains(t)) {
                t = w.end;
                moved = true;
            }
    }
    return t;
}

void SimulatedLifts::grant(Cabin &c, const QString &session, int stop, Seconds now)
{
    c.session = session;
    c.target = stop;
    c.doorFaulted = false;
    c.phase = Phase::Coming;
    // The wait for the cabin, as the simulator draws it (SPEC §14), after any time out of service.
    const Connector &l = lift(c);
    c.until = m_fault == Fault::Never ? kNever : serviceResumes(l, now) + m_random.exponential(l.meanWaitSeconds);
    m_changed = true;
}

void SimulatedLifts::advance(Seconds now, LiveSimulation &sim)
{
    for (Cabin &c : m_cabins)
        while (c.phase != Phase::Idle && c.phase != Phase::Open && now >= c.until)
            step(c, sim);
    for (Cabin &c : m_cabins)
        // The door fault: the door shuts after half its time, before a robot could be in.
        if (c.phase == Phase::Open && m_fault == Fault::Door && !c.doorFaulted && now >= c.until + lift(c).doorSeconds / 2) {
            c.doorFaulted = true; // the door shuts on its own, the session still held
            c.phase = Phase::Idle;
            m_changed = true;
        }
}

void SimulatedLifts::step(Cabin &c, LiveSimulation &sim)
{
    const Connector &l = lift(c);
    const Seconds t = c.until;
    switch (c.phase) {
    case Phase::Coming:
        c.stop = c.target;
        c.phase = Phase::Open;
        break;
    case Phase::Closing: {
        // The robot standing at this stop's door rides along.
        const ConnectorStop &here = l.stops[static_cast<size_t>(c.stop)];
        const int hereLevel = m_home.levelIndex(here.level);
        c.robotAboard = !sim.aboard() && m_floor.level(sim.region()) == hereLevel
                        && distance(sim.position(), here.door) <= kBoardingMetres;
        if (c.robotAboard)
            sim.board();
        const int levels = std::abs(m_home.levelIndex(l.stops[static_cast<size_t>(c.target)].level) - hereLevel);
        c.phase = Phase::Moving;
        c.until = t + l.rideSecondsPerLevel * levels;
        break;
    }
    case Phase::Moving:
        c.stop = c.target;
        c.phase = Phase::Opening;
        c.until = t + l.doorSeconds;
        break;
    case Phase::Opening:
        c.phase = Phase::Open;
        if (c.robotAboard) {
            const ConnectorStop &there = l.stops[static_cast<size_t>(c.stop)];
            sim.alight(m_floor.indexOf(there.region), there.door);
            c.robotAboard = false;
        }
        break;
    case Phase::Idle:
    case Phase::Open:
        break;
    }
    c.until = std::max(c.until, t);
    m_changed = true;
}

int SimulatedLifts::carrying() const
{
    for (const Cabin &c : m_cabins)
        if (c.robotAboard)
            return c.connector;
    return -1;
}

std::vector<LiftState> SimulatedLifts::states(double stamp) const
{
    std::vector<LiftState> out;
    if (m_stale)
        return out;
    for (const Cabin &c : m_cabins) {
        const Connector &l = lift(c);
        LiftState s;
        s.liftTime = stamp;
        s.liftName = QString::fromStdString(l.id);
        for (const ConnectorStop &stop : l.stops)
            s.availableFloors.push_back(QString::fromStdString(stop.level));
        s.currentFloor = QString::fromStdString(l.stops[static_cast<size_t>(c.stop)].level);
        s.destinationFloor = QString::fromStdString(l.stops[static_cast<size_t>(c.target)].level);
        s.doorState = c.phase == Phase::Open ? lift::doorOpen
                      : c.phase == Phase::Closing || c.phase == Phase::Opening ? lift::doorMoving
                                                                               : lift::doorClosed;
        const int from = m_home.levelIndex(l.stops[static_cast<size_t>(c.stop)].level);
        const int to = m_home.levelIndex(l.stops[static_cast<size_t>(c.target)].level);
        s.motionState = c.phase == Phase::Moving || c.phase == Phase::Coming ? (to > from ? lift::motionUp : to < from ? lift::motionDown : lift::motionStopped)
                                                                             : lift::motionStopped;
        s.availableModes = {lift::modeHuman, lift::modeAgv};
        s.currentMode = lift::modeAgv;
        s.sessionId = c.session;
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace musb::robot
