#pragma once
// The studio's secrets — the robot's token, a database's password — live in the desktop's keychain
// (QtKeychain: the Secret Service of GNOME and others, KWallet), never in the settings file. A
// desktop without one (a plain X server, an offscreen test) remembers none: the caller keeps the
// secret for the session and says so.

#include <QObject>
#include <QString>

#include <functional>
#include <optional>

namespace musb::ui {

/// Reads, writes and forgets one secret by key; each call answers once, later, on context's thread
/// (and not at all once context is gone).
class Keychain final
{
public:
    /// value: the secret, "" when none is stored; nullopt when there is no keychain, why saying why.
    using ReadDone = std::function<void(const std::optional<QString> &value, const QString &why)>;
    /// why: "" when stored, else why it could not be.
    using WriteDone = std::function<void(const QString &why)>;

    static void read(const QString &key, QObject *context, ReadDone done);
    static void write(const QString &key, const QString &secret, QObject *context, WriteDone done);
    static void forget(const QString &key);
    /// read() waited for (at most timeoutMs, the events of the wait processed): for a start that
    /// needs the secret before it can go on (reopening the last database).
    static std::optional<QString> readNow(const QString &key, int timeoutMs = 5000);
};

} // namespace musb::ui
