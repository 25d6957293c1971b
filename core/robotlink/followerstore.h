#pragma once
// Where a followed search is kept (SPEC §8, §11): the day's detections and the history of the plans
// sent. The database implements it (DatabaseRecorder); without one nothing is kept.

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
    /// A plan as it was dispatched (the plan JSON with its plan_id) and whom it searched for.
    virtual void recordPlan(const Date &date, const std::vector<std::string> &residents,
                            const QByteArray &planJson) = 0;
};

} // namespace musb::robot
