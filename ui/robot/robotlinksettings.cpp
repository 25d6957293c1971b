#include "robotlinksettings.h"

#include <QCoreApplication>
#include <QSettings>

namespace musb::ui {

namespace {

QString pinKey(const QUrl &url)
{
    // Per host and port: a certificate accepted for one robot says nothing about another.
    return QStringLiteral("robot/pinned/%1_%2").arg(url.host()).arg(url.port(9090));
}

} // namespace

RobotLinkSettings RobotLinkSettings::load()
{
    QSettings s;
    RobotLinkSettings r;
    r.url = s.value(QStringLiteral("robot/url"), r.url).toString();
    r.nav2 = robot::parseNav2Layout(s.value(QStringLiteral("robot/nav2")).toString()).value_or(robot::Nav2Layout::Off);
    r.caFile = s.value(QStringLiteral("robot/ca_file")).toString();
    r.autoReplan = s.value(QStringLiteral("robot/auto_replan"), true).toBool();
    return r;
}

void RobotLinkSettings::save() const
{
    QSettings s;
    s.setValue(QStringLiteral("robot/url"), url);
    s.setValue(QStringLiteral("robot/nav2"), robot::nav2LayoutName(nav2));
    s.remove(QStringLiteral("robot/token")); // never in plain text
    s.setValue(QStringLiteral("robot/ca_file"), caFile);
    s.setValue(QStringLiteral("robot/auto_replan"), autoReplan);
}

QString RobotLinkSettings::tokenKey()
{
    return QStringLiteral("robot/token");
}

QString RobotLinkSettings::takeLegacyToken()
{
    QSettings s;
    const QString token = s.value(QStringLiteral("robot/token")).toString();
    s.remove(QStringLiteral("robot/token"));
    s.sync();
    return token;
}

QString RobotLinkSettings::urlProblem() const
{
    const QUrl u(url.trimmed());
    if (!u.isValid() || (u.scheme() != u"ws" && u.scheme() != u"wss") || u.host().isEmpty())
        return QCoreApplication::translate("musb::ui::RobotLinkSettings", "the robot's URL must be ws://HOST:PORT or wss://HOST:PORT");
    return {};
}

QByteArray RobotLinkSettings::pinnedCertificate(const QUrl &url)
{
    return QSettings().value(pinKey(url)).toByteArray();
}

void RobotLinkSettings::setPinnedCertificate(const QUrl &url, const QByteArray &sha256)
{
    QSettings s;
    if (sha256.isEmpty())
        s.remove(pinKey(url));
    else
        s.setValue(pinKey(url), sha256);
}

} // namespace musb::ui
