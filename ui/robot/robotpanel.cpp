#include "robotpanel.h"

#include "buttonrows.h"
#include "localeformat.h"

#include "keychain.h"
#include "linklogview.h"
#include "searchreportview.h"

#include "document/issuetranslation.h"
#include "document/qtstring.h"
#include "model/floor.h"

#include "robotlink/databaserecorder.h"
#include "store/store.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace musb::ui {

namespace {

using robot::LogLevel;
using robot::RosbridgeClient;

QPixmap lightPixmap(RobotPanel::Light light)
{
    QColor colour;
    switch (light) {
    case RobotPanel::Light::Off: colour = QColor(0x9a, 0x9a, 0x9a); break;
    case RobotPanel::Light::Connecting: colour = QColor(0xf0, 0xa8, 0x00); break;
    case RobotPanel::Light::Ready: colour = QColor(0x2e, 0xa0, 0x43); break;
    case RobotPanel::Light::Failed: colour = QColor(0xd0, 0x2a, 0x2a); break;
    }
    QPixmap pixmap(16, 16);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(colour.darker(150), 1));
    p.setBrush(colour);
    p.drawEllipse(QRectF(1.5, 1.5, 13, 13));
    return pixmap;
}

QFrame *banner(QWidget *parent, const QColor &background)
{
    auto *frame = new QFrame(parent);
    frame->setFrameShape(QFrame::StyledPanel);
    frame->setAutoFillBackground(true);
    QPalette pal = frame->palette();
    pal.setColor(QPalette::Window, background);
    frame->setPalette(pal);
    frame->hide();
    return frame;
}

/// A label for what the user may want to copy (the link's state, a fingerprint): it wraps and
/// its text can be selected.
QLabel *copyableLabel(QWidget *parent)
{
    auto *label = new QLabel(parent);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

/// A form row of a field that takes the room and a button beside it.
void addFieldWithButton(QFormLayout *form, const QString &label, QWidget *field, QWidget *button)
{
    auto *row = new QHBoxLayout;
    row->addWidget(field, 1);
    row->addWidget(button);
    form->addRow(label, row);
}

/// The poses per second worth drawing: one per frame of the primary screen.
int frameMs()
{
    const QScreen *screen = QGuiApplication::primaryScreen();
    const double hz = screen ? screen->refreshRate() : 60.0;
    return hz >= 10 && hz <= 1000 ? int(std::lround(1000.0 / hz)) : 16;
}

} // namespace

RobotPanel::RobotPanel(QWidget *parent)
    : QWidget(parent)
    , m_client(std::make_unique<RosbridgeClient>())
{
    setObjectName(QStringLiteral("RobotPanel"));
    m_timings.poseIntervalMs = frameMs();
    buildForm();
    // First among the detection's listeners, so that the replan latency starts when it arrives.
    connect(m_client.get(), &RosbridgeClient::detectionReceived, this, &RobotPanel::onDetectionArrived);
    connect(m_client.get(), &RosbridgeClient::stateChanged, this, &RobotPanel::onState);
    connect(m_client.get(), &RosbridgeClient::poseChanged, this, &RobotPanel::onPose);
    connect(m_client.get(), &RosbridgeClient::log, this, &RobotPanel::say);
    setLight(Light::Off, tr("Disconnected"));
    refreshQuery();
}

RobotPanel::~RobotPanel()
{
    // The child widgets outlive this destructor's body: a line edit losing focus as it is hidden
    // would call saveForm() on a RobotPanel that is no longer one (UBSan: vptr).
    for (QObject *child : findChildren<QObject *>())
        disconnect(child, nullptr, this, nullptr);
    // The follower refers to the client and the recorder: it goes first.
    m_session.reset();
    m_client->close();
}

void RobotPanel::buildForm()
{
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildConnectionBox());
    layout->addWidget(buildSearchBox());
    m_log = new LinkLogView(500, this);
    m_log->setMinimumHeight(90);
    auto *logBox = new QGroupBox(tr("Messages"), this);
    auto *logLayout = new QVBoxLayout(logBox);
    logLayout->setContentsMargins(4, 4, 4, 4);
    logLayout->addWidget(m_log);
    layout->addWidget(logBox, 1);

    const RobotLinkSettings s = RobotLinkSettings::load();
    m_url->setText(s.url);
    m_nav2->setCurrentIndex(m_nav2->findData(robot::nav2LayoutName(s.nav2)));
    loadToken();
    m_caFile->setText(s.caFile);
    m_autoReplan->setChecked(s.autoReplan);
    // Saved as the user goes: the settings survive a crash of the session.
    for (QLineEdit *edit : {m_url, m_token, m_caFile})
        connect(edit, &QLineEdit::editingFinished, this, &RobotPanel::saveForm);
    connect(m_url, &QLineEdit::textChanged, this, &RobotPanel::updateButtons);
    connect(m_nav2, &QComboBox::currentIndexChanged, this, &RobotPanel::saveForm);
    connect(m_autoReplan, &QCheckBox::toggled, this, [this](bool on) {
        saveForm();
        if (m_session) {
            robot::SearchSession::Options o = m_session->options();
            o.autoReplan = on;
            m_session->setOptions(o);
        }
    });
}

QWidget *RobotPanel::buildConnectionBox()
{
    auto *box = new QGroupBox(tr("Robot"), this);
    auto *form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_url = new QLineEdit(box);
    m_url->setObjectName(QStringLiteral("robotUrl"));
    m_url->setPlaceholderText(tr("ws://HOST:9090 or wss://HOST:9090"));
    form->addRow(tr("&URL"), m_url);
    m_nav2 = new QComboBox(box);
    m_nav2->setObjectName(QStringLiteral("robotNav2"));
    m_nav2->addItem(tr("Off (M-USB plan only)"), QStringLiteral("off"));
    m_nav2->addItem(tr("Humble / Jazzy goal"), QStringLiteral("humble"));
    m_nav2->addItem(tr("Kilted and later goal"), QStringLiteral("kilted"));
    m_nav2->setToolTip(tr("Also send nav2's navigate_through_poses goal, in this release's layout"));
    form->addRow(tr("nav&2"), m_nav2);
    m_token = new QLineEdit(box);
    m_token->setObjectName(QStringLiteral("robotToken"));
    m_token->setEchoMode(QLineEdit::PasswordEchoOnEdit);
    m_token->setPlaceholderText(tr("none"));
    form->addRow(tr("&Token"), m_token);
    m_tokenNote = new QLabel(box);
    m_tokenNote->setObjectName(QStringLiteral("robotTokenNote"));
    m_tokenNote->setWordWrap(true);
    m_tokenNote->setStyleSheet(QStringLiteral("color: #9a4000;"));
    m_tokenNote->hide();
    form->addRow(QString(), m_tokenNote);

    m_caFile = new QLineEdit(box);
    m_caFile->setObjectName(QStringLiteral("robotCaFile"));
    m_caFile->setPlaceholderText(tr("the system's CAs"));
    auto *browse = new QToolButton(box);
    browse->setText(QStringLiteral("…"));
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("CA certificates"), m_caFile->text(), tr("PEM files (*.pem *.crt);;All files (*)"));
        if (!f.isEmpty()) {
            m_caFile->setText(f);
            saveForm();
        }
    });
    addFieldWithButton(form, tr("CA file"), m_caFile, browse);

    m_pinned = copyableLabel(box);
    m_pinned->setObjectName(QStringLiteral("robotPinned"));
    m_forgetPin = new QPushButton(tr("Forget"), box);
    connect(m_forgetPin, &QPushButton::clicked, this, [this] {
        RobotLinkSettings::setPinnedCertificate(QUrl(m_url->text().trimmed()), {});
        updateButtons();
    });
    addFieldWithButton(form, tr("Pinned"), m_pinned, m_forgetPin);

    auto *status = new QHBoxLayout;
    m_lightIcon = new QLabel(box);
    m_lightIcon->setObjectName(QStringLiteral("robotLight"));
    m_status = copyableLabel(box);
    m_status->setObjectName(QStringLiteral("robotStatus"));
    m_connect = new QPushButton(tr("Connect"), box);
    m_connect->setObjectName(QStringLiteral("robotConnect"));
    connect(m_connect, &QPushButton::clicked, this, [this] { m_wanted ? disconnectFromRobot() : connectToRobot(); });
    status->addWidget(m_lightIcon, 0, Qt::AlignTop);
    status->addWidget(m_status, 1);
    status->addWidget(m_connect, 0, Qt::AlignTop);
    form->addRow(status);

    m_certBanner = banner(box, QColor(0xff, 0xf1, 0xd6));
    auto *certLayout = new QVBoxLayout(m_certBanner);
    m_certText = copyableLabel(m_certBanner);
    auto *certButtons = new QHBoxLayout;
    auto *accept = new QPushButton(tr("Accept this certificate"), m_certBanner);
    accept->setObjectName(QStringLiteral("robotAcceptCertificate"));
    auto *reject = new QPushButton(tr("Reject"), m_certBanner);
    connect(accept, &QPushButton::clicked, this, &RobotPanel::acceptCertificate);
    connect(reject, &QPushButton::clicked, this, &RobotPanel::rejectCertificate);
    certButtons->addStretch();
    certButtons->addWidget(reject);
    certButtons->addWidget(accept);
    certLayout->addWidget(m_certText);
    certLayout->addLayout(certButtons);
    form->addRow(m_certBanner);
    return box;
}

QWidget *RobotPanel::buildSearchBox()
{
    auto *box = new QGroupBox(tr("Search"), this);
    auto *layout = new QVBoxLayout(box);
    m_query = new QLabel(box);
    m_query->setObjectName(QStringLiteral("robotQuery"));
    m_query->setWordWrap(true);
    layout->addWidget(m_query);

    // Short enough for the panel's width in German too; a check box does not wrap.
    m_autoReplan = new QCheckBox(tr("Replan &automatically"), box);
    m_autoReplan->setToolTip(tr("As soon as the robot finds someone, plan anew for those still missing; off, the panel asks first"));
    m_autoReplan->setObjectName(QStringLiteral("robotAutoReplan"));
    layout->addWidget(m_autoReplan);

    m_dispatch = new QPushButton(tr("&Dispatch"), box);
    m_dispatch->setObjectName(QStringLiteral("robotDispatch"));
    m_cancel = new QPushButton(tr("&Cancel search"), box);
    m_cancel->setObjectName(QStringLiteral("robotCancel"));
    connect(m_dispatch, &QPushButton::clicked, this, &RobotPanel::dispatchSearch);
    connect(m_cancel, &QPushButton::clicked, this, &RobotPanel::cancelSearch);
    layout->addLayout(buttonRow({m_dispatch, m_cancel}));

    m_replanBanner = banner(box, QColor(0xe4, 0xf0, 0xff));
    auto *replanLayout = new QHBoxLayout(m_replanBanner);
    m_replanText = new QLabel(m_replanBanner);
    m_replanText->setWordWrap(true);
    auto *replan = new QPushButton(tr("&Replan now"), m_replanBanner);
    replan->setObjectName(QStringLiteral("robotReplanNow"));
    connect(replan, &QPushButton::clicked, this, [this] {
        m_replanBanner->hide();
        if (m_session)
            m_session->confirmReplan();
    });
    replanLayout->addWidget(m_replanText, 1);
    replanLayout->addWidget(replan);
    layout->addWidget(m_replanBanner);

    m_progress = new QProgressBar(box);
    m_progress->setObjectName(QStringLiteral("robotProgress"));
    m_progress->setTextVisible(false);
    m_progress->setMaximumHeight(10);
    m_progressText = new QLabel(box);
    m_progressText->setObjectName(QStringLiteral("robotProgressText"));
    m_progressText->setWordWrap(true); // never wider than the panel
    layout->addWidget(m_progress);
    layout->addWidget(m_progressText);

    m_outcome = new QLabel(box);
    m_outcome->setObjectName(QStringLiteral("robotOutcome"));
    m_outcome->setWordWrap(true);
    layout->addWidget(m_outcome);
    m_report = new SearchReportView(box);
    m_report->setMinimumHeight(110);
    layout->addWidget(m_report);
    return box;
}

RobotLinkSettings RobotPanel::formSettings() const
{
    RobotLinkSettings s;
    s.url = m_url->text().trimmed();
    s.nav2 = robot::parseNav2Layout(m_nav2->currentData().toString()).value_or(robot::Nav2Layout::Off);
    s.token = m_token->text();
    s.caFile = m_caFile->text().trimmed();
    s.autoReplan = m_autoReplan->isChecked();
    return s;
}

void RobotPanel::saveForm()
{
    formSettings().save(); // without the token
    if (m_token->text() != m_keptToken)
        storeToken(m_token->text(), false);
}

// The token from the keychain; one an older version left in the settings file in plain text
// leaves that file at once and goes to the keychain, or, without one, is kept for this session.
void RobotPanel::loadToken()
{
    if (const QString legacy = RobotLinkSettings::takeLegacyToken(); !legacy.isEmpty()) {
        m_token->setText(legacy);
        storeToken(legacy, true);
        return;
    }
    Keychain::read(RobotLinkSettings::tokenKey(), this, [this](const std::optional<QString> &token, const QString &) {
        if (!token)
            return; // nothing could have been remembered; the note shows once a token is typed
        m_keptToken = *token;
        if (m_token->text().isEmpty())
            m_token->setText(*token);
    });
}

void RobotPanel::storeToken(const QString &token, bool fromSettingsFile)
{
    if (token.isEmpty()) {
        Keychain::forget(RobotLinkSettings::tokenKey());
        m_keptToken.clear();
        showTokenNote({});
        return;
    }
    Keychain::write(RobotLinkSettings::tokenKey(), token, this, [this, token, fromSettingsFile](const QString &why) {
        if (why.isEmpty()) {
            m_keptToken = token;
            showTokenNote({});
            if (fromSettingsFile)
                say(LogLevel::Info, tr("The robot's token was moved from the settings file, where it was in plain text, "
                                       "to the desktop's keychain."));
            return;
        }
        const QString note = fromSettingsFile
                                 ? tr("The robot's token was in the settings file in plain text and is no longer stored there. "
                                      "The desktop's keychain cannot be reached (%1), so the token is kept only until the "
                                      "studio closes; type it again after a restart.")
                                 : tr("Not remembered: the desktop's keychain cannot be reached (%1). The token is kept "
                                      "only until the studio closes.");
        showTokenNote(note.arg(why));
        if (fromSettingsFile)
            say(LogLevel::Warning, note.arg(why));
    });
}

void RobotPanel::showTokenNote(const QString &note)
{
    m_tokenNote->setText(note);
    m_tokenNote->setVisible(!note.isEmpty());
}

void RobotPanel::setLinkTimings(const RosbridgeClient::Settings &timings)
{
    m_timings = timings;
}

RosbridgeClient::Settings RobotPanel::clientSettings(const RobotLinkSettings &form) const
{
    RosbridgeClient::Settings s = m_timings;
    s.url = QUrl(form.url);
    s.token = form.token.toUtf8();
    s.caFile = form.caFile;
    s.pinnedSha256 = RobotLinkSettings::pinnedCertificate(s.url);
    s.nav2 = form.nav2;
    return s;
}

void RobotPanel::setSnapshotSource(SnapshotSource source)
{
    m_source = std::move(source);
    refreshQuery();
}

void RobotPanel::setDatabase(std::shared_ptr<store::Store> store, const QString &home)
{
    // A search under way keeps recording where it began: m_recording keeps that store open.
    m_store = std::move(store);
    m_dbHome = home;
}

QString RobotPanel::statusText() const
{
    return m_status->text();
}

QString RobotPanel::progressText() const
{
    return m_progressText->text();
}

int RobotPanel::progressValue() const
{
    return m_progress->value();
}

// --- the link -----------------------------------------------------------------------------------

void RobotPanel::connectToRobot()
{
    const RobotLinkSettings form = formSettings();
    if (const QString problem = form.urlProblem(); !problem.isEmpty()) {
        setLight(Light::Failed, tr("Cannot connect: %1.").arg(problem));
        return;
    }
    saveForm();
    m_certBanner->hide();
    m_pendingCertificate.clear();
    m_client->close();
    m_client->setSettings(clientSettings(form));
    m_wanted = true;
    m_client->open();
    updateButtons();
}

void RobotPanel::disconnectFromRobot()
{
    m_wanted = false;
    m_client->close();
    setLight(Light::Off, tr("Disconnected"));
    updateButtons();
}

void RobotPanel::onState(RosbridgeClient::State state)
{
    const QString url = m_client->settings().url.toDisplayString();
    emit linkLive(state == RosbridgeClient::State::Ready);
    if (state == RosbridgeClient::State::Connecting) {
        setLight(Light::Connecting, tr("Connecting to %1…").arg(url));
        return;
    }
    if (state == RosbridgeClient::State::Ready) {
        setLight(Light::Ready, tr("Ready: connected to %1").arg(url));
        return;
    }
    if (!m_wanted) {
        setLight(Light::Off, tr("Disconnected"));
        return;
    }
    const robot::LinkFailure &failure = m_client->lastFailure();
    const QString why = failure.text;
    // Neither a refused token nor an untrusted certificate fixes itself: stop retrying and ask.
    using Kind = robot::LinkFailure::Kind;
    if (failure.kind == Kind::Untrusted && !failure.fingerprint.isEmpty()) {
        const QByteArray fingerprint = failure.fingerprint;
        m_pendingCertificate = fingerprint;
        m_pendingCertificateUrl = m_client->settings().url;
        m_certText->setText(tr("<b>The robot's certificate is not trusted.</b> Accept it only if this SHA-256 "
                               "fingerprint is the one shown on the robot:<br><tt>%1</tt>")
                                .arg(QString::fromLatin1(fingerprint)));
        m_certBanner->show();
        stopRetrying(tr("Failed: the robot's certificate is not trusted (see below)."));
        return;
    }
    if (failure.kind == Kind::Unauthorized) {
        stopRetrying(tr("Failed — HTTP 401: the robot refused the token. Check the token and connect again."));
        return;
    }
    if (!failure.retryable()) {
        stopRetrying(tr("Failed: %1").arg(why));
        return;
    }
    const int retry = m_client->retryDelayMs();
    setLight(Light::Failed, retry > 0 ? tr("Disconnected: %1 — retrying in %2 s").arg(why).arg(localeformat::number(retry / 1000.0, 1))
                                      : tr("Disconnected: %1").arg(why));
}

void RobotPanel::stopRetrying(const QString &text)
{
    m_wanted = false;
    setLight(Light::Failed, text);
    updateButtons();
    // Not from inside the client's own signal: it is still finishing the failed attempt.
    QMetaObject::invokeMethod(this, [this] {
        if (!m_wanted)
            m_client->close();
    }, Qt::QueuedConnection);
}

void RobotPanel::acceptCertificate()
{
    if (m_pendingCertificate.isEmpty())
        return;
    RobotLinkSettings::setPinnedCertificate(m_pendingCertificateUrl, m_pendingCertificate);
    say(LogLevel::Info, tr("accepted the certificate %1 for %2").arg(QString::fromLatin1(m_pendingCertificate),
                                                                    m_pendingCertificateUrl.authority()));
    m_pendingCertificate.clear();
    connectToRobot();
}

void RobotPanel::rejectCertificate()
{
    m_pendingCertificate.clear();
    m_certBanner->hide();
    setLight(Light::Failed, tr("Not connected: the robot's certificate was rejected."));
}

void RobotPanel::setLight(Light light, const QString &text)
{
    m_light = light;
    m_lightIcon->setPixmap(lightPixmap(light));
    m_status->setText(text);
}

void RobotPanel::onPose(const robot::RobotPose &pose)
{
    emit robotPoseChanged(pose.pose.x, pose.pose.y, pose.pose.yaw);
    if (!m_pre)
        return;
    const Floor &floor = m_pre->floor();
    const RegionIndex r = floor.regionAt(Point(pose.pose.x, pose.pose.y), std::min(m_level, floor.levelCount() - 1));
    if (r < 0)
        return; // between maps or off the floor: still in the last region as far as we know
    const QString id = qs(floor.regionId(r));
    if (id != m_region) {
        m_region = id;
        emit robotRegionChanged(id);
    }
}

void RobotPanel::setRobotLevel(int level)
{
    if (level == m_level)
        return;
    m_level = level;
    m_region.clear();
    emit robotLevelChanged(level);
}

// --- the search ---------------------------------------------------------------------------------

void RobotPanel::refreshQuery()
{
    const SnapshotPtr snap = m_source ? m_source() : nullptr;
    const bool searching = m_session && m_session->isActive();
    if (!searching && snap && snap->pre)
        m_pre = snap->pre;
    if (!snap || !snap->pre) {
        m_query->setText(tr("No query previewed yet: ask for a search in the search panel."));
    } else {
        const Query &q = snap->query;
        QStringList names;
        for (const std::string &id : q.find)
            names << residentName(id);
        const std::string &from = q.from.empty() ? snap->pre->home().robotStartRegion : q.from;
        QString text = tr("Find <b>%1</b> from %2 to %3, starting in %4 (%5).")
                           .arg(names.join(QStringLiteral(", ")).toHtmlEscaped(), localeformat::timeOfDay(q.start),
                                localeformat::timeOfDay(q.deadline), regionName(from).toHtmlEscaped(), localeformat::date(q.date));
        if (!snap->hasPlan())
            text += u' ' + tr("<span style='color:#b01c1c'>No plan: %1</span>")
                               .arg(snap->issues.empty() ? tr("the planner failed") : qs(snap->issues.front().message).toHtmlEscaped());
        m_query->setText(text);
    }
    updateButtons();
}

QString RobotPanel::residentName(const std::string &id) const
{
    const Resident *r = m_pre ? m_pre->home().findResident(id) : nullptr;
    return r && !r->name.empty() ? qs(r->name) : qs(id);
}

QString RobotPanel::endReason(const robot::SearchSession::Report &report)
{
    // The reasons name no feature of the home: an empty one does for the names.
    return report.reasonText.empty() ? report.reason : doc::translatedText(report.reasonText, Home{});
}

QString RobotPanel::regionName(const std::string &id) const
{
    const Region *r = m_pre ? m_pre->home().findRegion(id) : nullptr;
    return r && !r->name.empty() ? qs(r->name) : qs(id);
}

void RobotPanel::addSighting(const Detection &sighting)
{
    if (m_session && m_session->isActive())
        m_session->addSighting(sighting);
}

void RobotPanel::removeSighting(const Detection &sighting)
{
    if (m_session && m_session->isActive())
        m_session->removeSighting(sighting);
}

bool RobotPanel::dispatchSearch()
{
    const SnapshotPtr snap = m_source ? m_source() : nullptr;
    if (!snap || !snap->pre || !snap->hasPlan()) {
        say(LogLevel::Error, tr("nothing to dispatch: the preview has no plan for the query"));
        return false;
    }
    if (m_session && m_session->isActive())
        m_session->stop(tr("replaced by a new search"));
    m_session.reset(); // before the recorder it may use
    m_replanBanner->hide();
    m_pre = snap->pre;
    openDatabase(m_pre->home());
    robot::FollowerStore *store = nullptr;
    store = m_recorder.get();
    m_session = std::make_unique<robot::SearchSession>(*m_pre, *m_client, store);
    robot::SearchSession::Options options;
    options.nav2 = formSettings().nav2;
    options.autoReplan = m_autoReplan->isChecked();
    options.precomputeMs = m_pre->milliseconds();
    m_session->setOptions(options);
    // After the follower's own handler: a dispatch in between was the replan of this detection.
    connect(m_client.get(), &RosbridgeClient::detectionReceived, m_session.get(), [this] { m_detectionClock.invalidate(); });
    connect(m_session.get(), &robot::SearchSession::dispatched, this, &RobotPanel::onDispatched);
    connect(m_session.get(), &robot::SearchSession::redispatched, this, [this](const QString &id) {
        say(LogLevel::Info, tr("plan %1 sent again after reconnecting").arg(id));
    });
    connect(m_session.get(), &robot::SearchSession::residentFound, this, &RobotPanel::onFound);
    connect(m_session.get(), &robot::SearchSession::detected, this, [this](const Detection &d) {
        if (d.source == DetectionSource::Robot)
            emit robotDetected(d);
    });
    connect(m_session.get(), &robot::SearchSession::replanWaiting, this, &RobotPanel::onReplanWaiting);
    connect(m_session.get(), &robot::SearchSession::finished, this, &RobotPanel::onFinished);
    connect(m_session.get(), &robot::SearchSession::log, this, &RobotPanel::say);
    connect(m_session.get(), &robot::SearchSession::progressChanged, this, &RobotPanel::showProgress);
    connect(m_session.get(), &robot::SearchSession::liftChanged, this, [this] { showProgress(m_session->progress()); });
    connect(m_session.get(), &robot::SearchSession::levelChanged, this, [this](int level) {
        setRobotLevel(level); // the live robot is drawn on the level it rode to
        say(LogLevel::Info, tr("the robot is on %1").arg(QString::fromStdString(m_pre->home().levelName(level))));
        showProgress(m_session->progress());
    });
    connect(m_session.get(), &robot::SearchSession::goalFailed, this, [this](const robot::SearchSession::GoalFailure &f) {
        m_outcome->setText(tr("The robot did not carry out plan %1: %2. Planning again from where it is.").arg(f.planId, f.why));
    });
    m_report->startSearch(m_pre->home(), snap->query.find);
    m_replanMs.clear();
    m_outcome->setText(tr("Searching for %n resident(s)…", nullptr, int(snap->query.find.size())));
    try {
        // With a database the search reads the day's detections from it; the preview's are those.
        Query query = snap->query;
        if (store)
            query.seen.clear();
        m_session->start(query);
        setRobotLevel(m_session->robotLevel());
    } catch (const std::exception &e) {
        say(LogLevel::Error, tr("cannot plan the search: %1").arg(QString::fromUtf8(e.what())));
        m_outcome->setText(tr("Not dispatched: %1").arg(QString::fromUtf8(e.what())));
        m_session.reset();
        updateButtons();
        return false;
    }
    if (!m_wanted)
        connectToRobot();
    updateButtons();
    return true;
}

void RobotPanel::cancelSearch()
{
    if (m_session && m_session->isActive())
        m_session->stop(tr("cancelled by the user"));
}

void RobotPanel::openDatabase(const Home &home)
{
    m_recorder.reset();
    m_recording.reset();
    if (!m_store) {
        say(LogLevel::Info, tr("the home is not in a database: detections and plans are not kept"));
        return;
    }
    try {
        const QString name = m_dbHome.isEmpty() ? qs(home.name) : m_dbHome;
        if (!m_store->hasHome(name)) {
            say(LogLevel::Warning, tr("the database %1 holds no home named \"%2\": detections and plans are not kept")
                                       .arg(m_store->display(), name));
            return;
        }
        m_recording = m_store;
        m_recorder = std::make_unique<robot::DatabaseRecorder>(*m_recording, name, m_url->text().trimmed());
        say(LogLevel::Info, tr("detections and plans are kept in %1").arg(m_store->display()));
    } catch (const std::exception &e) {
        say(LogLevel::Error, tr("cannot open the database, detections are not kept: %1").arg(QString::fromUtf8(e.what())));
    }
}

void RobotPanel::onDetectionArrived()
{
    m_detectionClock.start();
}

void RobotPanel::onDispatched(const QString &planId, int number)
{
    if (number > 1 && m_detectionClock.isValid()) {
        m_replanMs.push_back(double(m_detectionClock.nsecsElapsed()) / 1e6);
        m_detectionClock.invalidate();
    }
    emit robotPathChanged(robotPath());
    if (number > 1) // the follower has logged the dispatch itself
        say(LogLevel::Info, tr("replanned for the %n resident(s) left: plan %1", nullptr,
                               int(m_session->report().notFound.size())).arg(planId));
}

QPolygonF RobotPanel::robotPath() const
{
    // What the robot drives: nav2's poses when a goal went out, else the plan's track.
    QPolygonF path;
    if (!m_session)
        return path;
    if (m_session->planHasGoal()) {
        for (const robot::PlanarPose &p : m_session->goalPoses())
            path << QPointF(p.x, p.y);
    } else if (const Plan *plan = m_session->plan()) {
        for (const Waypoint &w : plan->track.empty() ? plan->waypoints : plan->track)
            path << QPointF(w.position.x(), w.position.y());
    }
    return path;
}

void RobotPanel::showProgress(const robot::SearchSession::Progress &p)
{
    // What the search is about: the residents found of those sought, and the time left; the
    // current plan's rooms or waypoints are its detail.
    const robot::SearchSession::Report r = m_session ? m_session->report() : robot::SearchSession::Report();
    const int sought = int(r.found.size() + r.notFound.size());
    m_progress->setRange(0, std::max(1, sought));
    m_progress->setValue(int(r.found.size()));
    const QString plan = p.unit == robot::SearchSession::Progress::Unit::Waypoints
                             ? tr("%1 of %n waypoint(s)", nullptr, p.total).arg(p.done)
                             : tr("%1 of %n room(s) searched", nullptr, p.total).arg(p.done);
    QString text = tr("Found %1 of %2").arg(r.found.size()).arg(sought);
    if (m_session && m_session->isActive() && m_pre) {
        const Seconds left = std::max<Seconds>(0, m_session->deadline() - m_session->robotTime());
        text += tr(" · %n min left", nullptr, int(std::ceil(left / 60)));
    }
    text += tr(" · this plan: %1").arg(plan);
    if (m_session)
        text += tr(" · robot's clock %1").arg(localeformat::timeOfDay(m_session->robotTime(), localeformat::Precision::Seconds));
    if (m_session && m_pre && m_pre->floor().isMultiLevel()) {
        text += tr(" · on %1").arg(QString::fromStdString(m_pre->home().levelName(m_session->robotLevel())));
        if (const robot::LiftRide *ride = m_session->ride())
            text += QStringLiteral(" · ") + liftActivity(*ride);
    }
    if (m_session && !m_session->isActive())
        text = tr("Search over: %1").arg(text);
    m_progressText->setText(text);
}

QString RobotPanel::liftActivity(const robot::LiftRide &ride) const
{
    using Stage = robot::LiftRide::Stage;
    const robot::LiftRide::Request &r = ride.request();
    switch (ride.stage()) {
    case Stage::Calling:
        return tr("waiting for %1 at %2, %3 s").arg(r.liftLabel, r.fromFloorName).arg(qRound(ride.waitedSoFar()));
    case Stage::Boarding:
        return tr("boarding %1").arg(r.liftLabel);
    case Stage::Riding:
        return tr("riding %1 to %2").arg(r.liftLabel, r.toFloorName);
    case Stage::LoadingMap:
        return tr("loading the map of %1").arg(r.toFloorName);
    case Stage::Returning:
        return tr("%1 takes the robot back to %2").arg(r.liftLabel, r.fromFloorName);
    default:
        return {};
    }
}

void RobotPanel::onFound(const QString &resident, const QString &region, Seconds time)
{
    m_report->markFound(resident, region, time);
    const robot::SearchSession::Report r = m_session->report();
    m_outcome->setText(tr("Found %1 of %2: %3 in %4 at %5.")
                           .arg(r.found.size()).arg(r.found.size() + r.notFound.size())
                           .arg(residentName(resident.toStdString()), regionName(region.toStdString()), localeformat::timeOfDay(time)));
}

void RobotPanel::onReplanWaiting(const QString &resident)
{
    const size_t left = m_session ? m_session->report().notFound.size() : 0;
    m_replanText->setText(tr("Found %1. The robot keeps to its plan until you replan for the %n remaining.", nullptr, int(left))
                              .arg(residentName(resident.toStdString())));
    m_replanBanner->show();
}

void RobotPanel::onFinished(const robot::SearchSession::Report &report)
{
    m_replanBanner->hide();
    m_report->showReport(report);
    if (m_session)
        showProgress(m_session->progress());
    QString text = tr("<b>Search ended at %1: %2.</b> Found %3, not found %4 (%n plan(s) sent).", nullptr, report.plans)
                       .arg(localeformat::timeOfDay(report.end), endReason(report).toHtmlEscaped())
                       .arg(report.found.size())
                       .arg(report.notFound.size());
    if (report.failed())
        text = QStringLiteral("<span style='color:#b01c1c'>%1</span> ").arg(tr("The robot could not carry out the search: the staff take over.")) + text;
    m_outcome->setText(text);
    updateButtons();
    emit searchFinished(report);
}

void RobotPanel::updateButtons()
{
    m_connect->setText(m_wanted ? tr("Disconnect") : tr("Connect"));
    const SnapshotPtr snap = m_source ? m_source() : nullptr;
    m_dispatch->setEnabled(snap && snap->pre && snap->hasPlan());
    m_cancel->setEnabled(m_session && m_session->isActive());
    const QUrl url(m_url->text().trimmed());
    const QByteArray pin = RobotLinkSettings::pinnedCertificate(url);
    m_pinned->setText(pin.isEmpty() ? tr("none")
                                    : tr("<tt>%1…%2</tt>").arg(QString::fromLatin1(pin.left(11)), QString::fromLatin1(pin.right(11))));
    m_pinned->setToolTip(QString::fromLatin1(pin));
    m_forgetPin->setEnabled(!pin.isEmpty());
}

void RobotPanel::say(LogLevel level, const QString &line)
{
    m_log->append(level, line);
}

} // namespace musb::ui
