#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace musb::ui {

namespace {

const QString languageSettingKey = QStringLiteral("language");
const char *const languageTranslatorMark = "musbLanguageTranslator";

// QLocale("de") is de_DE; a bare "en" means the source strings, with QLocale's en_US formats.
QLocale localeForLanguage(const QString &language)
{
    return language.isEmpty() ? QLocale::system() : QLocale(language);
}

} // namespace

QStringList Language::available()
{
    return {QStringLiteral("en"), QStringLiteral("de")};
}

QString Language::nativeName(const QString &language)
{
    const QLocale locale(language);
    QString name = locale.nativeLanguageName();
    if (!name.isEmpty())
        name[0] = name[0].toUpper();
    return language == QLatin1String("en") ? QStringLiteral("English") : name; // notr: its own name
}

QString Language::chosen()
{
    const QString stored = QSettings().value(languageSettingKey).toString();
    return available().contains(stored) ? stored : QString();
}

void Language::setChosen(const QString &language)
{
    QSettings settings;
    if (language.isEmpty())
        settings.remove(languageSettingKey);
    else
        settings.setValue(languageSettingKey, language);
}

QLocale Language::effectiveLocale()
{
    return localeForLanguage(chosen());
}

QString Language::install(QCoreApplication &app)
{
    for (QTranslator *old : app.findChildren<QTranslator *>()) {
        if (old->property(languageTranslatorMark).toBool()) {
            QCoreApplication::removeTranslator(old);
            delete old;
        }
    }
    const QLocale locale = effectiveLocale();
    QLocale::setDefault(locale);

    auto keep = [&](QTranslator *t, bool loaded) {
        t->setProperty(languageTranslatorMark, true);
        if (loaded && QCoreApplication::installTranslator(t))
            return t;
        delete t;
        return static_cast<QTranslator *>(nullptr);
    };
    auto load = [&](const QString &file, const QString &dir) {
        auto *t = new QTranslator(&app);
        return keep(t, t->load(locale, file, QStringLiteral("_"), dir));
    };
    const QTranslator *studio = nullptr;
    // English is the source; other languages go through uiLanguages() to their catalogue.
    if (locale.language() != QLocale::English && locale.language() != QLocale::C) {
        // Qt's own strings (standard buttons, file dialogs) come from qt6-translations-l10n, if present.
        load(QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
        studio = load(QStringLiteral("musb-studio"), QStringLiteral(":/i18n"));
    }
    if (studio)
        return studio->language().section(u'_', 0, 0);
    // In English (or a language the studio does not speak) the source strings, and the
    // English catalogue for their plural forms: "1 room", "3 rooms" for "%n room(s)".
    auto *plurals = new QTranslator(&app);
    keep(plurals, plurals->load(QStringLiteral(":/i18n/musb-studio_en.qm")));
    return QStringLiteral("en");
}

} // namespace musb::ui
