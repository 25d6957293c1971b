#pragma once
// Where a followed search is kept (SPEC §8, §11, §15): the day's detections, the regions the robot
// searched, and the history of the plans sent. The database implements it (DatabaseRecorder); without one nothing is kept.

#include "model/date.h"
#include "model/home.h"

#include <QByteArray>

#include <string>
#include <vector>

namespace musb::robot {

/// The follower's memory; implementations may throw (the follower logs it and carries on).
class FollowerStore
{
public:
    virtual ~FollowerStore() = default;
    /// The detections of date known before the search started (they feed L_lkr).
    virtual std::vector<Detection> detections(const Date &date) = 0;
    virtual void addDetection(const Date &date, const Detection &detection) = 0;
    /// The regions the robot searched, and when: the night learns who was not there (SPEC §15).
    virtual void addSearches(const Date &date, const std::vector<RegionSearch> &searches) = 0;
    /// A plan as it was dispatched (the plan JSON with its plan_id) and whom it searched for.
    virtual void recordPlan(const Date &date, const std::vector<std::string> &residents,
                            const QByteArray &planJson) = 0;
};

} // namespace musb::robot
