#include "planning/transitionsystem.h"

#include "model/floor.h"

#include <algorithm>

namespace musb {

TransitionSystem::TransitionSystem(const Floor &floor, const Parameters &params)
    : m_regionCount(floor.regionCount())
{
    // Eq. 13: s'_k first (index k), then per region its search states and its drive states.
    for (RegionIndex k = 0; k < m_regionCount; ++k)
        m_states.push_back({StateKind::Idle, k, -1, 0});
    std::vector<int> searchBase(static_cast<size_t>(m_regionCount));
    std::vector<std::vector<int>> driveBase(static_cast<size_t>(m_regionCount));
    for (RegionIndex k = 0; k < m_regionCount; ++k) {
        searchBase[static_cast<size_t>(k)] = stateCount();
        for (int j = 0; j < floor.searchSteps(k) - 1; ++j)
            m_states.push_back({StateKind::Searching, k, -1, j});
        const auto &drives = floor.drives(k);
        for (size_t i = 0; i < drives.size(); ++i) {
            const DrivePath &d = drives[i];
            driveBase[static_cast<size_t>(k)].push_back(stateCount());
            for (int j = 0; j < d.steps - 1; ++j)
                m_states.push_back({StateKind::Driving, k, d.to, j, static_cast<int>(i)});
        }
    }

    const auto search = [&](RegionIndex k, int j) {
        const int steps = floor.searchSteps(k);
        Action a;
        a.kind = ActionKind::Search;
        a.from = a.region = k;
        a.phase = j;
        a.length = steps;
        // The last action of the sequence returns to s'_k (Fig. 4).
        a.successor = j + 1 < steps ? searchBase[static_cast<size_t>(k)] + j : k;
        a.attractivity = 1.0 / floor.area(k);
        a.startsSearch = j == 0;
        return a;
    };
    const auto drive = [&](RegionIndex k, int index, int j) {
        const DrivePath &d = floor.drives(k)[static_cast<size_t>(index)];
        Action a;
        a.kind = ActionKind::Drive;
        a.from = k;
        a.to = d.to;
        a.region = j < d.crossSteps ? k : d.to; // region(α) switches at T^{d,cross}
        a.phase = j;
        a.length = d.steps;
        a.successor = j + 1 < d.steps ? driveBase[static_cast<size_t>(k)][static_cast<size_t>(index)] + j : d.to;
        a.drive = index;
        a.attractivity = params.b / floor.area(a.region);
        if (d.isRide()) {
            // In the cabin nobody is seen: no reward between the doors (SPEC §14).
            const Real metresPerStep = params.robotSpeed * params.dt;
            const Real boardAt = d.cross - d.rideLength;
            const Real at = (j + 0.5) * metresPerStep;
            if (metresPerStep > 0 && at > boardAt && at < d.cross)
                a.attractivity = 0;
            if (j == 0) {
                a.ride = static_cast<int>(m_rides.size());
                m_rides.push_back({k, index});
            }
        }
        a.entersRegion = j == d.crossSteps;
        a.barrable = j >= d.crossSteps;
        return a;
    };

    // Eq. 14, grouped by the state the action is taken in.
    for (int s = 0; s < stateCount(); ++s) {
        m_actionBegin.push_back(actionCount());
        const State st = m_states[static_cast<size_t>(s)];
        switch (st.kind) {
        case StateKind::Idle: {
            Action rest;
            rest.kind = ActionKind::Rest;
            rest.from = rest.region = st.region;
            rest.successor = st.region;
            rest.attractivity = params.a / floor.area(st.region);
            m_actions.push_back(rest);
            m_actions.push_back(search(st.region, 0));
            for (size_t i = 0; i < floor.drives(st.region).size(); ++i)
                m_actions.push_back(drive(st.region, static_cast<int>(i), 0));
            break;
        }
        case StateKind::Searching:
            m_actions.push_back(search(st.region, st.phase + 1));
            break;
        case StateKind::Driving:
            m_actions.push_back(drive(st.region, st.drive, st.phase + 1));
            break;
        }
    }
    m_actionBegin.push_back(actionCount());
}

std::span<const TransitionSystem::Action> TransitionSystem::actionsOf(int s) const
{
    const auto begin = static_cast<size_t>(actionBegin(s));
    const auto end = static_cast<size_t>(actionBegin(s + 1));
    return {m_actions.data() + begin, end - begin};
}

Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
closedRides(const TransitionSystem &system, const Floor &floor, Seconds start, Seconds dt, int steps)
{
    const auto &rides = system.rides();
    const auto pathOf = [&](const TransitionSystem::Ride &r) -> const DrivePath & {
        return floor.drives(r.from)[static_cast<size_t>(r.drive)];
    };
    const bool any = !rides.empty() && floor.hasOutOfService();
    Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> closed;
    if (!any)
        return closed;
    closed.resize(steps, static_cast<Eigen::Index>(rides.size()));
    for (int i = 0; i < steps; ++i)
        for (size_t r = 0; r < rides.size(); ++r)
            closed(i, static_cast<Eigen::Index>(r)) = floor.driveOpenAt(pathOf(rides[r]), start + i * dt) ? 0 : 1;
    return closed;
}

} // namespace musb
