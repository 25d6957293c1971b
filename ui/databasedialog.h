#pragma once
// File → Open from database…: a SQLite file or a postgresql:// URL, and the password when the
// server wants one. The password is never in the settings, the recent list or the URL shown
// again; once the database opens it goes to the desktop's keychain, if there is one (HomeSession).

#include <QDialog>

class QLabel;
class QLineEdit;

namespace musb::ui {

/// Asks where the database is. location() is what the user typed with any password taken out of
/// it (remembered in the settings); password() is the one typed or in the URL (kept only in the keychain).
class DatabaseDialog final : public QDialog
{
    Q_OBJECT
public:
    explicit DatabaseDialog(QWidget *parent = nullptr);

    void setLocation(const QString &location);
    /// The database without its password: a file path or postgresql://user@host:port/db.
    QString location() const;
    QString password() const;
    /// Whether the password is asked for (PostgreSQL URLs only; the field is always shown, and
    /// enabled for those).
    bool asksPassword() const;
    /// Why the last try failed, shown above the buttons; the fields keep what was typed.
    void showError(const QString &error);
    /// A URL with its password removed (the text as typed otherwise), and that password.
    static QString withoutPassword(const QString &text, QString *password = nullptr);

private:
    void update();

    QLineEdit *m_location;
    QLineEdit *m_password;
    QLabel *m_passwordLabel;
    QLabel *m_error;
};

} // namespace musb::ui
