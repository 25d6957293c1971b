// The studio speaks German when the system's locale or the preference says so: the menus, the
// docks and the toolbars; dates and times in the locale's format; the preference wins over
// the system's locale and takes effect at the next install().

#include "language.h"
#include "localeformat.h"
#include "homesession.h"
#include "mainwindow.h"
#include "preferencesdialog.h"
#include "preview/previewcontroller.h"
#include "preview/searchpanel.h"

#include "model/date.h"

#include <QDockWidget>
#include <QLibraryInfo>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QToolBar>
#include <QTest>

using namespace musb::ui;

namespace {

QStringList menuTitles(const MainWindow &w)
{
    QStringList titles;
    for (QAction *a : w.menuBar()->actions())
        titles << a->text();
    return titles;
}

// Every menu entry, dock title and toolbar action text, in the window's order.
QStringList visibleTexts(const MainWindow &w)
{
    QStringList texts;
    std::function<void(const QMenu *)> walk = [&](const QMenu *m) {
        for (QAction *a : m->actions()) {
            if (a->isSeparator())
                continue;
            texts << a->text();
            if (a->menu())
                walk(a->menu());
        }
    };
    for (QAction *a : w.menuBar()->actions()) {
        texts << a->text();
        if (a->menu())
            walk(a->menu());
    }
    for (const QDockWidget *d : w.findChildren<QDockWidget *>())
        texts << d->windowTitle();
    for (const QToolBar *t : w.findChildren<QToolBar *>()) {
        texts << t->windowTitle();
        for (QAction *a : t->actions())
            if (!a->isSeparator() && !a->text().isEmpty())
                texts << a->text() << a->toolTip();
    }
    return texts;
}

} // namespace

class TestLanguage : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    void cleanup()
    {
        Language::setChosen({});
        QLocale::setDefault(QLocale::c());
    }

    void preferenceGivesGerman()
    {
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        MainWindow w;
        w.setInteractive(false);
        const QStringList titles = menuTitles(w);
        QVERIFY2(titles.contains(QStringLiteral("&Datei")), qPrintable(titles.join(u' ')));
        QVERIFY2(titles.contains(QStringLiteral("&Bearbeiten")), qPrintable(titles.join(u' ')));
        QVERIFY2(titles.contains(QStringLiteral("&Ansicht")), qPrintable(titles.join(u' ')));
        QCOMPARE(QLocale().language(), QLocale::German);
        // Qt's own strings too, where qt6-translations-l10n is installed.
        if (QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_de.qm")))
            QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Abbrechen"));
    }

    // Built in English and in German, the same menus, docks and toolbars show other words,
    // except for the few that German shares with English.
    void everyMenuDockAndToolbarIsTranslated()
    {
        Language::setChosen(QStringLiteral("en"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
        QStringList english;
        {
            MainWindow w;
            w.setInteractive(false);
            english = visibleTexts(w);
        }
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        MainWindow w;
        w.setInteractive(false);
        const QStringList german = visibleTexts(w);
        QCOMPARE(german.size(), english.size());
        QVERIFY(english.contains(QStringLiteral("&File")));
        const QSet<QString> shared = {QStringLiteral("Simulation"), QStringLiteral("&Simulation"), QStringLiteral("Start"),
                                      QStringLiteral("Status"), QStringLiteral("Export"), QStringLiteral("Plan"),
                                      QStringLiteral("Experiment"), QStringLiteral("&Experiment…"),
                                      // the planners' names, as musb --strategy spells them
                                      QStringLiteral("musb-belief"), QStringLiteral("musb")};
        QStringList same;
        for (qsizetype i = 0; i < english.size(); ++i)
            if (english[i] == german[i] && !english[i].isEmpty() && !shared.contains(english[i]))
                same << english[i];
        QVERIFY2(same.isEmpty(), qPrintable(QStringLiteral("still English in German: ") + same.join(QStringLiteral(" | "))));
    }

    void englishWhenChosen()
    {
        Language::setChosen(QStringLiteral("en"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
        MainWindow w;
        w.setInteractive(false);
        QVERIFY(menuTitles(w).contains(QStringLiteral("&File")));
    }

    // English speaks in plurals, not "(s)": the English catalogue's forms are installed.
    void englishPluralsInWords()
    {
        auto roomsSearched = [](int n) {
            return QCoreApplication::translate("musb::ui::RobotPanel", "%1 of %n room(s) searched", nullptr, n).arg(0);
        };
        Language::setChosen(QStringLiteral("en"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
        QCOMPARE(roomsSearched(1), QStringLiteral("0 of 1 room searched"));
        QCOMPARE(roomsSearched(4), QStringLiteral("0 of 4 rooms searched"));
        QCOMPARE(QCoreApplication::translate("musb::doc::FloorVerbs", "Move %n vertices", nullptr, 1), QStringLiteral("Move 1 vertex"));
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        QCOMPARE(roomsSearched(1), QStringLiteral("0 von 1 Raum durchsucht"));
        QCOMPARE(roomsSearched(4), QStringLiteral("0 von 4 Räumen durchsucht"));
        // The system's C locale (no LANG) is English too.
        QLocale::setDefault(QLocale::c());
        Language::setChosen({});
        if (QLocale::system().language() == QLocale::C || QLocale::system().language() == QLocale::English) {
            QCOMPARE(Language::install(*qApp), QStringLiteral("en"));
            QCOMPARE(roomsSearched(2), QStringLiteral("0 of 2 rooms searched"));
        }
    }

    // Run by the ctest tst_language_lang_de with LANG=de_DE.UTF-8 and no preference.
    void systemLocaleIsTheDefault()
    {
        const QString expected = qEnvironmentVariable("MUSB_TEST_SYSTEM_LANGUAGE");
        if (expected.isEmpty())
            QSKIP("run by the ctest tst_language_lang_de, with LANG=de_DE.UTF-8");
        QVERIFY(Language::chosen().isEmpty());
        QCOMPARE(Language::install(*qApp), expected);
        QCOMPARE(QLocale().name(), QStringLiteral("de_DE"));
        MainWindow w;
        w.setInteractive(false);
        QVERIFY2(menuTitles(w).contains(QStringLiteral("&Datei")), qPrintable(menuTitles(w).join(u' ')));
    }

    void preferencesDialogStoresTheChoice()
    {
        PreferencesDialog dialog;
        QCOMPARE(dialog.selectedLanguage(), QString());
        dialog.selectLanguage(QStringLiteral("de"));
        QVERIFY(dialog.apply());
        QCOMPARE(Language::chosen(), QStringLiteral("de"));
        QVERIFY(!dialog.apply()); // nothing changed the second time
        dialog.selectLanguage(QString());
        QVERIFY(dialog.apply());
        QCOMPARE(Language::chosen(), QString());
    }

    void datesAndTimesFollowTheLocale_data()
    {
        QTest::addColumn<QString>("locale");
        QTest::addColumn<QString>("time");
        QTest::addColumn<QString>("withSeconds");
        QTest::addColumn<QString>("date");
        QTest::newRow("de") << "de_DE" << "13:30" << "13:30:05" << "17.12.2026";
        QTest::newRow("en_US") << "en_US" << "1:30 PM" << "1:30:05 PM" << "12/17/2026";
        QTest::newRow("C") << "C" << "13:30" << "13:30:05" << "2026-12-17";
    }

    void datesAndTimesFollowTheLocale()
    {
        QFETCH(QString, locale);
        QFETCH(QString, time);
        QFETCH(QString, withSeconds);
        QFETCH(QString, date);
        QLocale::setDefault(QLocale(locale));
        const musb::Seconds t = 13 * 3600 + 30 * 60 + 5;
        QCOMPARE(localeformat::timeOfDay(t), time);
        QCOMPARE(localeformat::timeOfDay(t, localeformat::Precision::Seconds), withSeconds);
        QCOMPARE(localeformat::date(musb::Date{2026, 12, 17}), date);
        QCOMPARE(localeformat::timeOfDay(24 * 3600), QStringLiteral("24:00")); // a deadline at midnight
        QVERIFY(localeformat::dateEditFormat().contains(QStringLiteral("ddd")));
    }

    // The German studio at 1366×768 with a search previewed, as resources/screenshots/studio-de.png.
    void germanScreenshot()
    {
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        MainWindow w;
        w.setInteractive(false);
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        musb::Query q;
        q.find = {"r01", "r04", "r09"};
        q.date = musb::Date{2024, 3, 4};
        q.start = 13.5 * 3600;
        q.deadline = q.start + 45 * 60;
        w.preview()->setQuery(q);
        QVERIFY(QTest::qWaitFor([&] { return !w.preview()->isPlanning() && w.preview()->current(); }, 20000));
        QVERIFY(w.preview()->current()->hasPlan());
        w.preview()->setTime(q.start + 14 * 60);
        w.fitToFloor();
        QTest::qWait(100);
        const QString dir = QStringLiteral(MUSB_BINARY_DIR "/shots");
        QDir().mkpath(dir);
        const QImage shot = w.grab().toImage();
        QCOMPARE(shot.size() / shot.devicePixelRatio(), QSize(1366, 768));
        QVERIFY(shot.save(dir + QStringLiteral("/studio-de.png")));
    }

    void unknownStoredLanguageMeansTheSystems()
    {
        QSettings().setValue(QStringLiteral("language"), QStringLiteral("xx"));
        QCOMPARE(Language::chosen(), QString());
        QCOMPARE(Language::effectiveLocale(), QLocale::system());
    }
};

QTEST_MAIN(TestLanguage)
#include "tst_language.moc"
