#pragma once
// `musb robot-sim` (SPEC §11): a simulated robot behind a rosbridge server. It executes the
// /musb/plan it receives (or drives a navigate_through_poses goal's poses) in the simulated home on
// a clock that starts at the plan's start time and runs `speedup` times faster than real time, and
// publishes its pose at 2 Hz of real time, the residents it sees, its progress, and the goal's
// feedback and result — as rosbridge_server and nav2 send them: an action_result for every goal
// (status 4, 5 or 6 with result true and nav2's result object for the release; result false with
// rosbridge's error text for a goal it cannot convert), feedback in the release's fields.

#include "livesimulation.h"
#include "receivedplan.h"
#include "rosbridgeserver.h"
#include "simulatedlifts.h"

#include "model/home.h"
#include "planning/planningcontext.h"
#include "simulation/simulator.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

namespace musb {
class Precomputation;
class SimWorld;
}

namespace musb::robot {

/// The simulated robot: a RosbridgeServer, a LiveSimulation and their clock.
class RobotSimServer final : public QObject
{
    Q_OBJECT

public:
    /// Which nav2 release to answer as (the result's and the feedback's fields; which goal
    /// layout converts). Any: either layout, answered in the shape that goes with it.
    enum class Nav2Release { Any, Humble, Jazzy, Kilted };
    /// A fault to play, for trying a client against a robot whose nav2 fails.
    enum class GoalFault {
        None,
        Abort,  ///< every goal is aborted (status 6) after faultAfter simulated seconds
        Reject, ///< nav2 rejects every goal: rosbridge never answers, the connection stays held
    };

    struct Options final
    {
        RosbridgeServer::Options server;
        Nav2Release nav2 = Nav2Release::Any;
        GoalFault fault = GoalFault::None;
        Seconds faultAfter = 0;
        double speedup = 1;          ///< simulated seconds per real second
        std::uint64_t seed = 1;
        int poseIntervalMs = 500;    ///< /amcl_pose, /musb/status and goal feedback: 2 Hz
        int tickIntervalMs = 50;     ///< how often the simulation catches up with real time
        Date date;                   ///< the day simulated until a plan names another
        SimulatedLifts::Fault liftFault = SimulatedLifts::Fault::None;
        QString liftRequestsTopic = QString::fromLatin1(topic::liftRequests);
        QString liftStatesTopic = QString::fromLatin1(topic::liftStates);
    };

    /// home must be valid.
    explicit RobotSimServer(Home home, QObject *parent = nullptr);
    ~RobotSimServer() override;

    /// Builds the simulation and starts listening; false with *error when it cannot bind.
    bool start(const Options &options, QString *error = nullptr);
    void stop();

    RosbridgeServer &server() { return m_server; }
    const LiveSimulation &simulation() const { return *m_sim; }
    /// The plan being executed ("" if none).
    QString planId() const { return m_plan ? m_plan->planId : QString(); }
    /// The level whose map nav2 has (index into Home::levels), and the robot's.
    int mapLevel() const { return m_mapLevel; }
    int robotLevel() const;

signals:
    void log(const QString &line);
    void planStarted(const QString &planId);
    /// A nav2 goal accepted and under way; ended with its action_msgs/GoalStatus (4, 5, 6).
    void goalStarted(const QString &goalId);
    void goalEnded(const QString &goalId, int goalStatus);

private:
    void build(const Date &date);
    void onReceived(RosbridgeServer::ClientId client, const RosbridgeMessage &message);
    void onPlan(RosbridgeServer::ClientId client, const PlanMessage &message);
    void onCancel(const QString &planId);
    void onGoal(RosbridgeServer::ClientId client, const RosbridgeMessage &message);
    void onCancelGoal(RosbridgeServer::ClientId client, const QString &goalId);
    void onTick();
    void onLiftRequest(RosbridgeServer::ClientId client, const RosbridgeMessage &message);
    void onLoadMap(RosbridgeServer::ClientId client, const RosbridgeMessage &message);
    void onInitialPose(const InitialPose &pose);
    void publishLiftStates();
    void onReport();
    void publishSightings();
    void publishStatus(PlanStatus::State state);
    void endPlan(PlanStatus::State state);
    void endGoal(int goalStatus, const QString &errorText = {});
    QJsonObject resultValues(int goalStatus, const QString &errorText) const;
    bool kiltedShape() const;
    double stamp() const;

    PlanningContext m_planning; ///< the simulated home's; one pre-computation per simulated day
    Options m_options;
    RosbridgeServer m_server;
    std::shared_ptr<const Precomputation> m_pre;
    std::unique_ptr<SimWorld> m_world;
    std::unique_ptr<LiveSimulation> m_sim;
    std::unique_ptr<SimulatedLifts> m_lifts; ///< a building's lifts; null without any
    int m_mapLevel = 0;
    Date m_date;
    bool m_running = false;        ///< the clock runs once a plan or goal has arrived
    QTimer m_tick;
    QTimer m_report;
    QElapsedTimer m_realClock;
    qint64 m_lastTickMs = 0;

    std::optional<ReceivedPlan> m_plan;
    QString m_goalId;
    RosbridgeServer::ClientId m_goalClient = 0;
    Seconds m_goalStart = 0;
    bool m_goalKilted = false;     ///< the running goal came in Kilted's layout
};

/// "any", "humble", "jazzy", "kilted"; nullopt for anything else.
std::optional<RobotSimServer::Nav2Release> parseNav2Release(const QString &name);

} // namespace musb::robot
