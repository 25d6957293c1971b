#include "liftride.h"

#include <QJsonObject>

#include <cmath>

namespace musb::robot {

namespace {

QString seconds(Seconds s)
{
    return QStringLiteral("%1 s").arg(std::lround(std::max(0.0, s)));
}

QString loadMapError(int result)
{
    switch (result) {
    case lift::loadMapDoesNotExist:
        return QStringLiteral("the map does not exist");
    case 2:
        return QStringLiteral("the map's data is invalid");
    case 3:
        return QStringLiteral("the map's metadata is invalid");
    default:
        return QStringLiteral("an undefined failure");
    }
}

} // namespace

LiftRide::LiftRide(RosbridgeClient &client, const QString &requester, QObject *parent)
    : QObject(parent)
    , m_client(client)
    , m_requester(requester)
{
    m_wall.start();
    m_stale.setSingleShot(true);
    m_mapTimer.setSingleShot(true);
    connect(&client, &RosbridgeClient::liftStateReceived, this, &LiftRide::onState);
    connect(&client, &RosbridgeClient::serviceResponded, this, &LiftRide::onService);
    connect(&m_repeat, &QTimer::timeout, this, &LiftRide::sendRequest);
    connect(&m_stale, &QTimer::timeout, this, [this] {
        const bool inCabin = m_stage == Stage::Riding || m_stage == Stage::Returning;
        fail(Failure::Stale,
             QStringLiteral("%1's state went stale: no word from it for %2").arg(m_request.liftLabel, seconds(m_limits.staleMs / 1000.0)),
             !inCabin);
    });
    connect(&m_mapTimer, &QTimer::timeout, this, [this] {
        m_mapFailure = QStringLiteral("the map of %1 did not load: no answer from %2 in %3")
                           .arg(m_request.toFloorName, QLatin1String(topic::loadMap), seconds(m_limits.mapTimeoutMs / 1000.0));
        m_mapCall.clear();
        m_destination = m_request.fromFloor;
        setStage(Stage::Returning);
        sendRequest();
    });
}

LiftRide::~LiftRide()
{
    if (isActive())
        endSession();
}

Seconds LiftRide::clock() const
{
    // The lift's own clock when it stamps its states (a simulated lift runs faster than the
    // wall), else the wall's.
    return m_liftTime > 0 ? m_liftTime : m_wall.elapsed() / 1000.0;
}

void LiftRide::start(const Request &request, double stamp)
{
    if (isActive())
        abort(QStringLiteral("a new ride began"));
    m_request = request;
    m_stamp = stamp;
    m_session = QStringLiteral("%1:%2").arg(m_requester).arg(++m_rides);
    m_destination = request.fromFloor;
    m_sessionOurs = false;
    m_liftTime = 0;
    m_started = -1; // set by the lift's first state: its clock
    m_waited = 0;
    m_mapCall.clear();
    m_mapFailure.clear();
    setStage(Stage::Calling);
    sendRequest();
    m_repeat.start(m_limits.requestEveryMs);
    m_stale.start(m_limits.staleMs);
    emit log(LogLevel::Info, QStringLiteral("calling %1 to %2 (session %3)").arg(request.liftLabel, request.fromFloorName, m_session));
}

void LiftRide::abort(const QString &why)
{
    if (isActive())
        fail(Failure::Stopped, why, m_stage != Stage::Riding && m_stage != Stage::Returning);
}

QString LiftRide::describe() const
{
    switch (m_stage) {
    case Stage::Calling:
        return QStringLiteral("waiting for %1 at %2, %3").arg(m_request.liftLabel, m_request.fromFloorName,
                                                             seconds(waitedSoFar()));
    case Stage::Boarding:
        return QStringLiteral("boarding %1").arg(m_request.liftLabel);
    case Stage::Riding:
        return QStringLiteral("riding %1 to %2").arg(m_request.liftLabel, m_request.toFloorName);
    case Stage::LoadingMap:
        return QStringLiteral("loading the map of %1").arg(m_request.toFloorName);
    case Stage::Returning:
        return QStringLiteral("%1 takes the robot back to %2").arg(m_request.liftLabel, m_request.fromFloorName);
    case Stage::Done:
        return QStringLiteral("arrived on %1").arg(m_request.toFloorName);
    case Stage::Failed:
    case Stage::Idle:
        break;
    }
    return {};
}

void LiftRide::setStage(Stage stage)
{
    m_stage = stage;
    m_stageStart = m_started < 0 ? 0 : clock();
    emit stageChanged(stage, describe());
}

void LiftRide::sendRequest()
{
    if (m_stage != Stage::Calling && m_stage != Stage::Boarding && m_stage != Stage::Riding && m_stage != Stage::Returning)
        return;
    const LiftRequest r{m_request.lift, m_stamp, m_session, lift::requestAgvMode, m_destination, lift::doorOpen};
    m_client.send(makePublish(m_client.settings().liftRequestsTopic, encodeLiftRequest(r)),
                  QStringLiteral("lift-request:") + m_request.lift);
}

void LiftRide::endSession()
{
    const LiftRequest r{m_request.lift, m_stamp, m_session, lift::requestEndSession, m_destination, lift::doorClosed};
    m_client.send(makePublish(m_client.settings().liftRequestsTopic, encodeLiftRequest(r)),
                  QStringLiteral("lift-request:") + m_request.lift);
}

void LiftRide::onState(const LiftState &s)
{
    if (!isActive() || s.liftName != m_request.lift)
        return;
    m_stale.start(m_limits.staleMs);
    if (s.liftTime > 0)
        m_liftTime = s.liftTime;
    if (m_started < 0) {
        m_started = clock();
        m_stageStart = m_started;
    }
    const bool ours = s.sessionId == m_session;
    if (m_sessionOurs && !ours) {
        fail(Failure::SessionTaken,
             QStringLiteral("%1 was taken by another session (%2)").arg(m_request.liftLabel, s.sessionId.isEmpty() ? QStringLiteral("none") : s.sessionId),
             m_stage == Stage::Calling || m_stage == Stage::Boarding);
        return;
    }
    m_sessionOurs = m_sessionOurs || ours;
    const bool openAt = [&](const QString &floor) {
        return ours && s.currentFloor == floor && s.doorState == lift::doorOpen && s.motionState != lift::motionUp
               && s.motionState != lift::motionDown;
    }(m_destination);
    switch (m_stage) {
    case Stage::Calling:
        if (openAt) {
            m_waited = since(m_started);
            setStage(Stage::Boarding);
            emit log(LogLevel::Info, QStringLiteral("%1 is open at %2 after %3: the robot goes in")
                                         .arg(m_request.liftLabel, m_request.fromFloorName, seconds(m_waited)));
        } else if (since(m_started) > m_request.waitLimit) {
            fail(Failure::NeverCame, QStringLiteral("%1 did not come to %2 within %3")
                                         .arg(m_request.liftLabel, m_request.fromFloorName, seconds(m_request.waitLimit)));
        }
        break;
    case Stage::Boarding:
        if (!openAt) {
            fail(Failure::DoorClosed, QStringLiteral("%1's door closed before the robot was in").arg(m_request.liftLabel));
        } else if (since(m_stageStart) >= m_request.doorSeconds) {
            m_destination = m_request.toFloor;
            setStage(Stage::Riding);
            sendRequest();
        }
        break;
    case Stage::Riding:
        if (openAt && s.currentFloor == m_request.toFloor) {
            loadMap();
        } else if (since(m_stageStart) > m_request.rideLimit) {
            fail(Failure::NeverCame, QStringLiteral("%1 did not reach %2 within %3")
                                         .arg(m_request.liftLabel, m_request.toFloorName, seconds(m_request.rideLimit)),
                 false);
        }
        break;
    case Stage::Returning:
        if (openAt && s.currentFloor == m_request.fromFloor)
            fail(Failure::MapFailed, m_mapFailure + QStringLiteral("; %1 took the robot back to %2").arg(m_request.liftLabel, m_request.fromFloorName));
        else if (since(m_stageStart) > m_request.rideLimit)
            fail(Failure::MapFailed, m_mapFailure + QStringLiteral("; and %1 did not take the robot back to %2 within %3")
                                                        .arg(m_request.liftLabel, m_request.fromFloorName, seconds(m_request.rideLimit)),
                 false);
        break;
    default:
        break;
    }
}

void LiftRide::loadMap()
{
    if (m_request.mapUrl.isEmpty()) { // the robot's maps are not ours to switch
        succeed();
        return;
    }
    setStage(Stage::LoadingMap);
    m_mapCall = QStringLiteral("musb-load-map:%1").arg(m_session);
    m_client.send(makeCallService(QLatin1String(topic::loadMap), {{QStringLiteral("map_url"), m_request.mapUrl}}, m_mapCall,
                                  QLatin1String(topic::loadMapType)));
    m_mapTimer.start(m_limits.mapTimeoutMs);
}

void LiftRide::onService(const QString &id, const QString &service, bool result, const QJsonValue &values)
{
    Q_UNUSED(service);
    if (m_stage != Stage::LoadingMap || id != m_mapCall)
        return;
    m_mapTimer.stop();
    m_mapCall.clear();
    const QJsonValue code = values.toObject().value(QStringLiteral("result"));
    if (result && code.isDouble() && code.toInt() == lift::loadMapSuccess) {
        succeed();
        return;
    }
    // rosbridge's error text when the call failed; LoadMap's result code when nav2 said no.
    const QString why = !result ? values.toString()
                        : code.isDouble() ? QStringLiteral("result %1 (%2)").arg(code.toInt()).arg(loadMapError(code.toInt()))
                                          : QStringLiteral("an answer without a result");
    m_mapFailure = QStringLiteral("the map of %1 (%2) did not load: %3").arg(m_request.toFloorName, m_request.mapUrl, why);
    emit log(LogLevel::Warning, m_mapFailure + QStringLiteral("; nav2 still has %1's map, so the lift takes the robot back")
                                                   .arg(m_request.fromFloorName));
    m_destination = m_request.fromFloor;
    setStage(Stage::Returning);
    sendRequest();
}

void LiftRide::succeed()
{
    const RobotPose pose{m_request.arrival, QStringLiteral("map"), m_stamp};
    m_client.send(makePublish(QLatin1String(topic::initialPose), encodeInitialPose(pose)));
    Result r;
    r.ok = true;
    end(r);
}

void LiftRide::fail(Failure failure, const QString &why, bool whereabouts)
{
    Result r;
    r.failure = failure;
    r.why = why;
    r.whereabouts = whereabouts;
    end(r);
}

void LiftRide::end(Result r)
{
    endSession();
    m_repeat.stop();
    m_stale.stop();
    m_mapTimer.stop();
    r.waited = m_waited;
    r.took = m_started < 0 ? 0 : since(m_started);
    m_stage = r.ok ? Stage::Done : Stage::Failed;
    emit stageChanged(m_stage, r.ok ? describe() : r.why);
    if (r.ok)
        emit log(LogLevel::Info, QStringLiteral("rode %1 to %2 (waited %3, %4 in all)")
                                     .arg(m_request.liftLabel, m_request.toFloorName, seconds(r.waited), seconds(r.took)));
    else
        emit log(r.failure == Failure::Stopped ? LogLevel::Info : LogLevel::Warning, r.why);
    emit finished(r);
}

} // namespace musb::robot
