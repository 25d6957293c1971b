#pragma once
// What the robot panel's tests share: the robot link tests' helpers (the default home, a fixed
// date, a free port, a query), a snapshot made the way the preview makes one, a simulated robot's
// options.

#include <QMetaType> // before previewsnapshot.h, whose Q_DECLARE_METATYPE needs it

#include "preview/previewsnapshot.h"
// linktesthelpers.h reads MUSB_FLOORPLANS: named here so that tests/CMakeLists.txt, which looks one
// include deep, defines it for the sources that include this header.
#include "../../robotlink/linktesthelpers.h"
#include "robotlink/robotsimserver.h"
#include "robotlink/rosbridgeclient.h"
#include "robotlink/searchsession.h"

#include "document/homefile.h"
#include "planning/planner.h"

#include <QTcpServer>

#include <algorithm>
#include <cmath>
#include <memory>

namespace musb::test {

/// A snapshot as the preview's background planner gives one: the input and its plan.
inline ui::SnapshotPtr snapshot(std::shared_ptr<const Precomputation> pre, const Query &q)
{
    auto s = std::make_shared<ui::PreviewSnapshot>();
    s->generation = 1;
    s->query = q;
    Planner planner(*pre);
    s->plan = std::make_shared<const Plan>(planner.plan(q));
    s->pre = std::move(pre);
    return s;
}

inline robot::RobotSimServer::Options simOptions(quint16 port, double speedup)
{
    robot::RobotSimServer::Options o;
    o.server.port = port;
    o.speedup = speedup;
    o.seed = 7;
    o.date = testDate();
    return o;
}

/// Quick retries, so that a test sees a reconnection within a second or two.
inline robot::RosbridgeClient::Settings fastLink()
{
    robot::RosbridgeClient::Settings s;
    s.firstRetryMs = 100;
    s.maxRetryMs = 500;
    s.poseIntervalMs = 16;
    return s;
}

/// Whether kept (a database's detections) holds the session's detections and each find of report.
inline bool keepsEveryFind(const std::vector<Detection> &kept, const std::vector<Detection> &seen,
                           const robot::SearchSession::Report &report)
{
    if (kept.size() != seen.size())
        return false;
    return std::all_of(report.found.begin(), report.found.end(), [&](const robot::SearchSession::Found &f) {
        return std::any_of(kept.begin(), kept.end(), [&](const Detection &d) {
            return d.resident == f.resident && d.region == f.region && std::abs(d.time - f.time) < 1;
        });
    });
}

} // namespace musb::test
