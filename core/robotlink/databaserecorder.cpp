#include "databaserecorder.h"

#include "store/store.h"

namespace musb::robot {

DatabaseRecorder::DatabaseRecorder(store::Store &store, QString home, QString robot)
    : m_store(store)
    , m_home(std::move(home))
    , m_robot(std::move(robot))
{
}

std::vector<Detection> DatabaseRecorder::detections(const Date &date)
{
    return m_store.detections(m_home, date);
}

void DatabaseRecorder::addDetection(const Date &date, const Detection &detection)
{
    m_store.addDetections(m_home, date, {detection});
}

void DatabaseRecorder::addSearches(const Date &date, const std::vector<RegionSearch> &searches)
{
    m_store.addSearches(m_home, date, searches);
}

void DatabaseRecorder::recordPlan(const Date &date, const std::vector<std::string> &residents,
                                  const QByteArray &planJson)
{
    m_store.recordPlan(m_home, date, residents, planJson, m_robot);
}

} // namespace musb::robot
