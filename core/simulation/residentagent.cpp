#include "simulation/residentagent.h"

#include "model/floor.h"
#include "planning/planner.h"
#include "simulation/simworld.h"

#include <cmath>

namespace musb {

ResidentAgent::ResidentAgent(const SimWorld &world, int resident, const ResidentBehaviour &behaviour,
                             std::uint64_t seed)
    : m_world(world)
    , m_resident(resident)
    , m_behaviour(behaviour)
    , m_random(seed)
{
    // Skips are drawn once for the whole day, so that every run's day is one coherent day.
    for (size_t i = 0; i < m_world.resident(resident).appointments.size(); ++i)
        m_skip.push_back(m_random.chance(behaviour.pMiss));
    if (behaviour.habits) {
        const Weekday today = m_world.precomputation().date().weekday();
        for (const Habit &h : drawHabits(world, resident, behaviour.habitSeed))
            if (h.on(today))
                m_habits.push_back(h);
    }
}

bool ResidentAgent::available(Seconds t) const
{
    const auto &apps = m_world.resident(m_resident).appointments;
    for (size_t i = 0; i < apps.size(); ++i)
        if (!apps[i].available && !m_skip[i] && t >= apps[i].start && t < apps[i].end)
            return false;
    return true;
}

std::optional<size_t> ResidentAgent::agenda(Seconds t) const
{
    // The appointment under way, else the next one it is time to leave for.
    const SimResidentProfile &profile = m_world.resident(m_resident);
    for (size_t i = t >= m_endedBy ? m_ended : 0; i < profile.appointments.size(); ++i) {
        const SimAppointment &a = profile.appointments[i];
        if (m_skip[i] || t >= a.end)
            continue;
        if (t >= a.start)
            return i;
        // rep-to-rep distance plus how far from rep the walk may start and end: early enough.
        const Real walk = (m_world.distances(m_resident)(m_region, a.region) + m_world.radius(m_region)
                           + m_world.radius(a.region)) / profile.speed;
        if (std::isfinite(walk) && t >= a.start - walk - m_behaviour.appointmentLead)
            return i;
        return std::nullopt; // appointments are sorted and do not overlap
    }
    return std::nullopt;
}

RegionIndex ResidentAgent::drawSpareRegion(Seconds t)
{
    // A habit under way draws her there with its strength (a draw only in a world with habits).
    for (const Habit &h : m_habits)
        if (h.window.contains(t) && m_random.chance(m_behaviour.habitStrength))
            return h.region;
    const Floor &floor = m_world.floor();
    const std::vector<Real> &weights = m_world.resident(m_resident).spareWeights;
    for (int attempt = 0; attempt < 100; ++attempt) {
        RegionIndex r = -1;
        if (m_behaviour.uniformSpareTime) {
            r = m_random.below(floor.regionCount());
        } else {
            Real u = m_random.uniform();
            for (size_t i = 0; i < weights.size() && r < 0; ++i) {
                u -= weights[i];
                if (u < 0)
                    r = static_cast<RegionIndex>(i);
            }
            if (r < 0)
                r = static_cast<RegionIndex>(weights.size()) - 1;
        }
        if (m_region < 0 || std::isfinite(m_world.distances(m_resident)(m_region, r)))
            return r;
    }
    return m_region;
}

void ResidentAgent::settle(RegionIndex r)
{
    m_region = r;
    m_position = m_world.randomPointIn(r, m_random);
    m_walking = false;
}

void ResidentAgent::start(Seconds t)
{
    const SimResidentProfile &profile = m_world.resident(m_resident);
    m_region = profile.room; // where the day's reasoning starts (agenda() needs a region)
    m_heading = agenda(t);
    if (m_heading && t >= profile.appointments[*m_heading].start) {
        settle(profile.appointments[*m_heading].region);
    } else {
        m_heading.reset();
        settle(drawSpareRegion(t));
    }
    m_nextSpareChoice = t + m_random.exponential(m_behaviour.spareDwellMean);
}

void ResidentAgent::goTo(RegionIndex target, Seconds t)
{
    const Point q = m_world.randomPointIn(target, m_random);
    if (target == m_region && !m_walking)
        return; // already there: stay where one stands
    m_walk = PathFollower(m_world.walk(m_resident, m_region, m_position, target, q, t, m_random));
    m_walking = true;
}

void ResidentAgent::update(Seconds t, Seconds dt)
{
    const SimResidentProfile &profile = m_world.resident(m_resident);
    if (t >= m_endedBy) { // ended appointments are skipped by agenda() anyway
        while (m_ended < profile.appointments.size() && t >= profile.appointments[m_ended].end)
            ++m_ended;
        m_endedBy = t;
    }
    const std::optional<size_t> due = agenda(t);
    if (due) {
        if (m_heading != due) {
            m_heading = due;
            goTo(profile.appointments[*due].region, t);
        }
    } else if (m_heading) {
        m_heading.reset(); // the appointment is over: spare time from now on
        m_nextSpareChoice = t;
    }
    if (!m_heading && !m_walking && t >= m_nextSpareChoice) {
        goTo(drawSpareRegion(t), t);
        if (!m_walking) // stays where it is: the next choice after another dwell
            m_nextSpareChoice = t + m_random.exponential(m_behaviour.spareDwellMean);
    }
    if (!m_walking)
        return;
    Real budget = profile.speed * dt;
    while (budget > 0 && !m_walk.done()) {
        budget -= m_walk.advance(budget);
        if (m_walk.atCrossing())
            m_walk.cross(); // residents are not bound by the robot's barred regions
    }
    m_position = m_walk.position();
    m_region = m_walk.region();
    if (m_walk.done()) {
        m_walking = false;
        // The spare-time dwell counts from the arrival.
        m_nextSpareChoice = t + dt + m_random.exponential(m_behaviour.spareDwellMean);
    }
}

} // namespace musb
