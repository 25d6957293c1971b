#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace musb::ui {

// The studio's language: the system locale unless the user chose one in the preferences.
// The choice is read once at start (install()); a change takes effect at the next start.
class Language final
{
public:
    // The languages the studio speaks, as locale names ("en", "de"); English is the source.
    static QStringList available();
    // The language's own name ("Deutsch", "English").
    static QString nativeName(const QString &language);

    // The stored choice: a name from available(), or empty for the system's locale.
    static QString chosen();
    static void setChosen(const QString &language);

    // The locale the studio runs in: the chosen language, else the system's.
    static QLocale effectiveLocale();

    // Makes effectiveLocale() the default QLocale (dates, times, numbers) and installs the
    // studio's and Qt's own translations for it, replacing those a previous call installed.
    // In English, only the English plural forms ("1 room" for "%n room(s)") are installed.
    // Returns the language whose studio translation is in use ("en" if none was needed).
    static QString install(QCoreApplication &app);
};

} // namespace musb::ui
