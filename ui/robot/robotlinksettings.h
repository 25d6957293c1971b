#pragma once
// What the robot panel remembers between sessions (QSettings, group "robot"): the robot's URL,
// the nav2 layout, the CA file, replanning, and the certificates the user accepted. The bearer
// token is not among them: it lives in the desktop's keychain (ui/keychain.h).

#include "robotlink/rosbridgeclient.h"

#include <QByteArray>
#include <QString>
#include <QUrl>

namespace musb::ui {

/// The robot link's user settings, read from and written to QSettings.
struct RobotLinkSettings final
{
    QString url = QStringLiteral("ws://127.0.0.1:9090");
    robot::Nav2Layout nav2 = robot::Nav2Layout::Off;
    QString token; ///< never saved with the rest: it goes to the keychain under tokenKey()
    QString caFile;
    bool autoReplan = true;

    static RobotLinkSettings load();
    void save() const;

    /// The token's key in the keychain.
    static QString tokenKey();
    /// A token an older version left in the settings file in plain text, removed from it; "" if none.
    static QString takeLegacyToken();

    /// "" when the URL is usable, else what is wrong with it.
    QString urlProblem() const;

    /// The SHA-256 (hex, colon-separated) of the certificate the user accepted for url's host and
    /// port; "" if none.
    static QByteArray pinnedCertificate(const QUrl &url);
    static void setPinnedCertificate(const QUrl &url, const QByteArray &sha256);
};

} // namespace musb::ui
