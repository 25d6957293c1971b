#pragma once
// The care home's database as the follower's memory: detections and the robot's searches appended,
// plans kept in the plan history (musb::store::Store).

#include "followerstore.h"

#include <QString>

namespace musb::store {
class Store;
}

namespace musb::robot {

/// FollowerStore over one home of a Store.
class DatabaseRecorder final : public FollowerStore
{
public:
    /// robot: the robot's URL, kept with every plan sent.
    DatabaseRecorder(store::Store &store, QString home, QString robot);

    std::vector<Detection> detections(const Date &date) override;
    void addDetection(const Date &date, const Detection &detection) override;
    void addSearches(const Date &date, const std::vector<RegionSearch> &searches) override;
    void recordPlan(const Date &date, const std::vector<std::string> &residents,
                    const QByteArray &planJson) override;

private:
    store::Store &m_store;
    QString m_home;
    QString m_robot;
};

} // namespace musb::robot
