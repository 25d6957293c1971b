#pragma once
// One lift ride of the robot (SPEC §14), the way Open-RMF fleets ride a lift, over the robot's
// rosbridge link: ask the lift to the robot's floor in AGV mode with a session of our own, wait
// for it there with its door open in our session, let the robot in (the door open for the lift's
// door time), ask for the destination, wait for it there with the door open, switch nav2's map
// (/map_server/load_map) and set /initialpose at the lift's door on the new floor, and end the
// session. Each way a ride can fail ends it, with the session ended and a reason naming the lift:
// the lift not coming within its limit, its state going stale, the session taken by another, the
// door closing before the robot is in, the map not loading (the lift then takes the robot back to
// the floor whose map it still has). Nothing waits for ever.

#include "rosbridgeclient.h"
#include "rosbridgemessage.h"

#include "model/types.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

namespace musb::robot {

/// A ride's state machine; one ride at a time, started again for the next.
class LiftRide final : public QObject
{
    Q_OBJECT

public:
    /// Which ride: the lift, its two floors, and what the robot needs on arrival.
    struct Request final
    {
        QString lift;          ///< lift_name: the connector's id
        QString liftLabel;     ///< for people: "Lift A"
        QString fromFloor;     ///< level ids (LiftState's floor names)
        QString toFloor;
        QString fromFloorName; ///< "Ground floor"
        QString toFloorName;
        QString mapUrl;        ///< the destination level's map for nav2; empty: no map switch
        PlanarPose arrival;    ///< the lift's door on the destination level, in its frame
        Seconds waitLimit = 120; ///< the lift must come within this (3 × its mean wait)
        Seconds doorSeconds = 8; ///< the door open this long at our floor: the robot is in
        Seconds rideLimit = 120; ///< and reach the destination within this once asked
    };

    struct Limits final
    {
        int staleMs = 5000;       ///< no LiftState of the lift for this long: it went stale
        int requestEveryMs = 1000;///< the request is sent again this often, as fleet adapters do
        int mapTimeoutMs = 10000; ///< no answer from load_map for this long: the map did not load
    };

    enum class Stage { Idle, Calling, Boarding, Riding, LoadingMap, Returning, Done, Failed };
    Q_ENUM(Stage)

    enum class Failure { None, NeverCame, Stale, SessionTaken, DoorClosed, MapFailed, Stopped };

    /// How the ride ended; durations on the lift's clock (its states' lift_time, or the wall's).
    struct Result final
    {
        bool ok = false;
        Failure failure = Failure::None;
        QString why;           ///< "Lift A did not come to Ground floor within 120 s", …
        /// Failed: false if the robot may be in the cabin between floors (else it is where it started).
        bool whereabouts = true;
        Seconds waited = 0;    ///< from the first request to the door open at our floor
        Seconds took = 0;      ///< from the first request to the end
    };

    LiftRide(RosbridgeClient &client, const QString &requester, QObject *parent = nullptr);
    ~LiftRide() override;

    void setLimits(const Limits &limits) { m_limits = limits; }
    /// Starts the ride (ending any under way). `stamp` stamps the requests (the robot's clock).
    void start(const Request &request, double stamp = 0);
    /// Ends the ride now (the search stopped): the session is ended, finished() says Stopped.
    void abort(const QString &why);

    Stage stage() const { return m_stage; }
    bool isActive() const { return m_stage != Stage::Idle && m_stage != Stage::Done && m_stage != Stage::Failed; }
    const Request &request() const { return m_request; }
    QString sessionId() const { return m_session; }
    /// For people: "waiting for Lift A, 35 s", "riding Lift A to First floor", …
    QString describe() const;
    /// Seconds since the lift was first heard from after the call (the lift's clock).
    Seconds waitedSoFar() const { return m_started < 0 ? 0 : since(m_started); }

signals:
    void stageChanged(musb::robot::LiftRide::Stage stage, const QString &text);
    void finished(const musb::robot::LiftRide::Result &result);
    void log(musb::robot::LogLevel level, const QString &line);

private:
    void onState(const LiftState &state);
    void onService(const QString &id, const QString &service, bool result, const QJsonValue &values);
    void sendRequest();
    void endSession();
    void setStage(Stage stage);
    void loadMap();
    void succeed();
    void fail(Failure failure, const QString &why, bool whereabouts = true);
    /// Either way: the session ended, the timers stopped, the times filled in, finished().
    void end(Result result);
    Seconds clock() const;
    Seconds since(Seconds t) const { return clock() - t; }

    RosbridgeClient &m_client;
    QString m_requester;
    Limits m_limits;
    Request m_request;
    QString m_session;
    int m_rides = 0;
    Stage m_stage = Stage::Idle;
    QString m_destination;        ///< the floor asked for now
    double m_stamp = 0;
    QTimer m_stale;
    QTimer m_repeat;
    QTimer m_mapTimer;
    QElapsedTimer m_wall;
    double m_liftTime = 0;        ///< the last state's lift_time (0: the lift gives none)
    double m_liftTimeAtWall = 0;  ///< m_wall's seconds when it came
    Seconds m_started = 0;
    Seconds m_stageStart = 0;
    Seconds m_waited = 0;
    QString m_mapCall;            ///< the load_map call's id
    QString m_mapFailure;         ///< why the map did not load (kept while the lift takes it back)
    bool m_sessionOurs = false;   ///< the lift has granted us the session
};

} // namespace musb::robot
