#pragma once
// The studio's side of the robot link (SPEC §11, issue 7): connect to the robot's rosbridge, show
// the link's state and log, dispatch the preview's query, follow it with replanning on detections,
// and end with who was found, where and when, and who was not.

#include <QMetaType> // before previewsnapshot.h, whose Q_DECLARE_METATYPE needs it

#include "preview/previewsnapshot.h"
#include "robotlinksettings.h"
#include "robotlink/searchsession.h"
#include "robotlink/rosbridgeclient.h"

#include <QElapsedTimer>
#include <QPolygonF>
#include <QWidget>

#include <functional>
#include <memory>

class QCheckBox;
class QComboBox;
class QFrame;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace musb::store {
class Store;
}
namespace musb::robot {
class DatabaseRecorder;
}

namespace musb::ui {

class LinkLogView;
class PreviewController;
class SearchReportView;

/// A dock's contents: the robot's connection settings, status light, log, Dispatch and Cancel,
/// the plan's progress and the search's report. Owns the RosbridgeClient and, per search, a
/// SearchSession over the previewed snapshot's Precomputation.
class RobotPanel final : public QWidget
{
    Q_OBJECT
public:
    /// What the status light shows.
    enum class Light { Off, Connecting, Ready, Failed };
    Q_ENUM(Light)

    /// Where the query and its Precomputation come from (the preview; a test's own snapshot).
    using SnapshotSource = std::function<SnapshotPtr()>;

    explicit RobotPanel(QWidget *parent = nullptr);
    ~RobotPanel() override;

    /// Dispatch searches the preview's current query over its snapshot's Precomputation.
    void setPreview(PreviewController *preview);
    void setSnapshotSource(SnapshotSource source);
    /// Re-reads the snapshot (the preview calls it on every new one): the query's summary.
    void refreshQuery();

    /// Keep detections and plans in this database, the open home's own (HomeSession::store()),
    /// under home; an empty home means the previewed home's name, used only if the database
    /// holds it. A null store: nothing is kept (a home file), and the log says so.
    void setDatabase(std::shared_ptr<store::Store> store, const QString &home = {});
    /// The link's timings (back-off, pings); URL, token, TLS and nav2 come from the form.
    void setLinkTimings(const robot::RosbridgeClient::Settings &timings);

    robot::RosbridgeClient &client() { return *m_client; }
    /// The current or last search (null before the first Dispatch): the same session class
    /// `musb dispatch` runs.
    robot::SearchSession *session() const { return m_session.get(); }
    Light light() const { return m_light; }
    QString statusText() const;
    /// The fingerprint of the certificate waiting for the user's decision ("" if none).
    QByteArray pendingCertificate() const { return m_pendingCertificate; }
    QString progressText() const;
    int progressValue() const;
    LinkLogView *logView() const { return m_log; }
    SearchReportView *reportView() const { return m_report; }
    /// detection handled by the panel → new plan handed to the socket, per replan (ms).
    const std::vector<double> &replanLatencies() const { return m_replanMs; }
    /// Why the search ended, in the studio's language (the session's reasons are English).
    static QString endReason(const robot::SearchSession::Report &report);

public slots:
    void connectToRobot();
    /// A sighting by staff (SPEC §15): a running search takes it at once and replans on a find.
    void addSighting(const musb::Detection &sighting);
    /// A sighting taken back in the studio: a running search lets go of it (and seeks again
    /// whom it had found).
    void removeSighting(const musb::Detection &sighting);
    void disconnectFromRobot();
    /// Plans the preview's query and sends it (connecting first if needed); false if it cannot.
    bool dispatchSearch();
    void cancelSearch();
    /// Trusts the certificate shown (remembered for this host and port) and connects again.
    void acceptCertificate();
    void rejectCertificate();
    /// The level the robot is on (SPEC §14): its poses are in that level's map frame. A ride
    /// changes it; the link reports that, until then the robot stays where it was.
    void setRobotLevel(int level);

public:
    int robotLevel() const { return m_level; }

signals:
    void robotLevelChanged(int level);
    /// The robot's pose entered another region of the floor.
    void robotRegionChanged(const QString &regionId);
    /// Every pose the link passes on (already coalesced by the client), map frame.
    void robotPoseChanged(double x, double y, double yaw);
    void linkLive(bool ready);
    /// The path of the plan the robot follows now (map frame): the first plan and every replan.
    void robotPathChanged(const QPolygonF &path);
    void searchFinished(const musb::robot::SearchSession::Report &report);
    /// A detection the robot reported during a search (the search keeps it in the database).
    void robotDetected(const musb::Detection &detection);

private:
    void buildForm();
    QWidget *buildConnectionBox();
    QWidget *buildSearchBox();
    RobotLinkSettings formSettings() const;
    void saveForm();
    void loadToken();
    void storeToken(const QString &token, bool fromSettingsFile);
    void showTokenNote(const QString &note);
    robot::RosbridgeClient::Settings clientSettings(const RobotLinkSettings &form) const;
    void onState(robot::RosbridgeClient::State state);
    void onPose(const robot::RobotPose &pose);
    void onDetectionArrived();
    void onDispatched(const QString &planId, int number);
    void showProgress(const robot::SearchSession::Progress &progress);
    /// What the robot does with a lift, for people ("waiting for Lift A at Ground floor, 35 s").
    QString liftActivity(const robot::LiftRide &ride) const;
    void onFound(const QString &resident, const QString &region, Seconds time);
    void onReplanWaiting(const QString &resident);
    void onFinished(const robot::SearchSession::Report &report);
    void setLight(Light light, const QString &text);
    void stopRetrying(const QString &text);
    QPolygonF robotPath() const;
    void updateButtons();
    void openDatabase(const Home &home);
    QString residentName(const std::string &id) const;
    QString regionName(const std::string &id) const;
    void say(robot::LogLevel level, const QString &line);

    // Form
    QLineEdit *m_url = nullptr;
    QComboBox *m_nav2 = nullptr;
    QLineEdit *m_token = nullptr;
    QLabel *m_tokenNote = nullptr; ///< where the token is (not) remembered
    QString m_keptToken;           ///< what the keychain holds
    QLineEdit *m_caFile = nullptr;
    QLabel *m_pinned = nullptr;
    QPushButton *m_forgetPin = nullptr;
    QPushButton *m_connect = nullptr;
    QLabel *m_lightIcon = nullptr;
    QLabel *m_status = nullptr;
    QFrame *m_certBanner = nullptr;
    QLabel *m_certText = nullptr;
    QLabel *m_query = nullptr;
    QCheckBox *m_autoReplan = nullptr;
    QPushButton *m_dispatch = nullptr;
    QPushButton *m_cancel = nullptr;
    QFrame *m_replanBanner = nullptr;
    QLabel *m_replanText = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_progressText = nullptr;
    QLabel *m_outcome = nullptr;
    SearchReportView *m_report = nullptr;
    LinkLogView *m_log = nullptr;

    // Link and search
    robot::RosbridgeClient::Settings m_timings;
    std::unique_ptr<robot::RosbridgeClient> m_client;
    bool m_wanted = false;
    Light m_light = Light::Off;
    QByteArray m_pendingCertificate;
    QUrl m_pendingCertificateUrl;
    SnapshotSource m_source;
    std::shared_ptr<const Precomputation> m_pre;       ///< of the search (or the last snapshot)
    std::shared_ptr<store::Store> m_store; ///< the open home's, shared with its session
    QString m_dbHome;
    std::shared_ptr<store::Store> m_recording; ///< where the search under way records (before m_recorder)
    std::unique_ptr<robot::DatabaseRecorder> m_recorder;
    std::unique_ptr<robot::SearchSession> m_session;
    QString m_region;                                   ///< the region the robot was last in
    int m_level = 0;                                    ///< the level it is on
    QElapsedTimer m_detectionClock;                     ///< since the last detection arrived
    std::vector<double> m_replanMs;
};

} // namespace musb::ui
