#include "simulation/simulator.h"

#include "model/floor.h"
#include "model/home.h"
#include "simulation/oraclestrategy.h"
#include "simulation/simworld.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace musb {

namespace {

constexpr Seconds kTimeEpsilon = 1e-9;

/// The residents' true state: the privileged door that only the oracle is handed (SPEC §13).
class AgentTruth final : public ResidentTruth
{
public:
    explicit AgentTruth(const SimResidents &residents)
        : m_residents(residents)
    {}
    Point position(int r) const override { return m_residents.agent(r).position(); }
    RegionIndex region(int r) const override { return m_residents.agent(r).region(); }
    bool available(int r, Seconds t) const override { return m_residents.agent(r).available(t); }

private:
    const SimResidents &m_residents;
};

} // namespace

SimulationOptions SimulationOptions::forHome(const Home &home)
{
    SimulationOptions options;
    options.residents.pMiss = 1 - home.params.pA;
    return options;
}

double SimulationResult::successRate() const
{
    return query.residents.empty() ? 0.0
                                   : static_cast<double>(found.size()) / query.residents.size();
}

std::vector<double> SimulationResult::searchTimesMinutes() const
{
    std::vector<double> minutes;
    for (const SimFound &f : found)
        minutes.push_back((f.time - query.start) / 60);
    return minutes;
}

double SimulationResult::meanSearchTimeMinutes() const
{
    const std::vector<double> minutes = searchTimesMinutes();
    if (minutes.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return std::accumulate(minutes.begin(), minutes.end(), 0.0) / minutes.size();
}

double SimulationResult::censoredTimeMinutes() const
{
    if (query.residents.empty())
        return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (const SimFound &f : found)
        sum += f.time - query.start;
    sum += static_cast<double>(query.residents.size() - found.size()) * (query.deadline - query.start);
    return sum / static_cast<double>(query.residents.size()) / 60;
}

Simulator::Simulator(const SimWorld &world, SimQuery query, const SimulationOptions &options,
                     std::uint64_t seed)
    : m_world(world)
    , m_query(std::move(query))
    , m_options(options)
    , m_seed(seed)
    , m_residents(world, options.residents, seed)
{
    m_residents.setQueried(m_query.residents);
    m_sighting.assign(static_cast<size_t>(world.residentCount()), -1);
}

Simulator::~Simulator() = default;

SimulationResult Simulator::run(Strategy &strategy)
{
    m_strategy = &strategy;
    const AgentTruth truth(m_residents);
    auto *oracle = dynamic_cast<OracleStrategy *>(&strategy); // SPEC §13: the oracle alone sees
    if (oracle)
        oracle->see(&truth);
    m_result = SimulationResult();
    if (m_options.staffSightings > 0)
        warmUpWithStaff();
    else
        m_residents.warmUp(m_query.start, m_options.warmup, m_options.tick);
    m_result.query = m_query; // with the staff's sightings, if any
    m_robot.emplace(m_world, m_query.from, m_seed, m_options.recordPath);
    m_seen = m_query.seen;
    m_nextFrame = m_query.start;
    detect(m_query.start);
    record(m_query.start);

    // Ticks counted from t0 (not summed), so that times stay exact.
    Seconds t = m_query.start;
    for (long k = 1; t < m_query.deadline - kTimeEpsilon && m_result.found.size() < m_query.residents.size(); ++k) {
        const Seconds next = std::min(m_query.start + static_cast<double>(k) * m_options.tick, m_query.deadline);
        m_residents.update(t, next - t);
        m_robot->advance(t, next - t, *this);
        t = next;
        detect(t);
        record(t);
    }
    m_result.end = t;
    m_robot->halt(t);
    m_result.actions = m_robot->takeActions();
    m_result.visits = m_robot->takeVisits();
    m_result.robotPath = m_robot->takePath();
    m_result.plans = strategy.plans();
    m_result.planMs = strategy.planMilliseconds();
    m_result.planDurationsMs = strategy.planDurationsMs();
    if (oracle)
        oracle->see(nullptr);
    m_strategy = nullptr;
    return std::move(m_result);
}

bool Simulator::next(SimRobot &robot, Seconds now)
{
    robot.start(m_strategy->next(view(now)), now);
    return true;
}

RobotView Simulator::view(Seconds t) const
{
    RobotView v;
    v.time = t;
    v.deadline = m_query.deadline;
    v.region = m_robot->region();
    v.position = m_robot->position();
    for (int r : m_query.residents)
        if (!m_residents.found(r))
            v.remaining.push_back(r);
    v.detections = &m_seen;
    return v;
}

void Simulator::warmUpWithStaff()
{
    // Who and when from a stream of their own, so that the residents' days stay the same.
    SimRandom random(mixSeed(m_seed, 0x7374616666ULL));
    const Seconds from = std::max(0.0, m_query.start - m_options.warmup);
    std::vector<std::pair<Seconds, int>> looks;
    for (int i = 0; i < m_options.staffSightings; ++i)
        looks.emplace_back(random.uniform(from, m_query.start), random.below(m_residents.count()));
    std::sort(looks.begin(), looks.end());
    std::vector<Seconds> stops;
    for (const auto &look : looks)
        stops.push_back(look.first);
    const Home &home = m_world.home();
    m_residents.warmUp(m_query.start, m_options.warmup, m_options.tick, stops, [&](size_t i) {
        const int r = looks[i].second;
        const ResidentAgent &agent = m_residents.agent(r);
        if (!m_residents.present(r) || agent.inTransit() || agent.region() < 0)
            return; // away for the day, or in a lift: nobody sees her
        m_query.seen.push_back({home.residents[static_cast<size_t>(r)].id, m_world.floor().regionId(agent.region()),
                                looks[i].first, DetectionSource::Staff});
    });
}

void Simulator::detect(Seconds t)
{
    // One detection per sighting: while in view in the same region, only its time moves on.
    for (const SimSighting &s : m_residents.sense(m_robot->position(), t, m_robot->sensingLevel())) {
        const size_t i = static_cast<size_t>(s.resident);
        if (s.fresh) {
            m_sighting[i] = static_cast<int>(m_result.detections.size());
            m_result.detections.push_back({s.resident, s.region, t, t, s.available, m_residents.queried(s.resident)});
            m_seen.push_back({m_world.home().residents[i].id, m_world.floor().regionId(s.region), t});
        } else {
            const size_t d = static_cast<size_t>(m_sighting[i]);
            m_result.detections[d].last = t;
            m_seen[m_query.seen.size() + d].time = t; // after the prior ones
        }
        if (!m_residents.find(s))
            continue;
        // Found: the robot stops for the interaction, and the strategy hears of it.
        m_result.found.push_back({s.resident, s.region, t, m_residents.agent(s.resident).position(), m_robot->position()});
        const bool resume = m_strategy->found(view(t), s.resident);
        m_robot->interact(t, m_options.interaction, resume);
    }
}

void Simulator::record(Seconds t)
{
    m_robot->record();
    if (m_options.traceInterval <= 0 || t < m_nextFrame - kTimeEpsilon)
        return;
    m_nextFrame += m_options.traceInterval;
    TraceFrame frame;
    frame.time = t;
    frame.robot = m_robot->position();
    frame.robotRegion = m_robot->region();
    for (int r = 0; r < m_residents.count(); ++r) {
        frame.residents.push_back(m_residents.agent(r).position());
        frame.residentRegions.push_back(m_residents.agent(r).region());
    }
    m_result.trace.push_back(std::move(frame));
}

} // namespace musb
