// The first view (issue 29, item 1): a fresh start — no file, a new HOME — opens the default home
// fitted to the canvas, not as a speck at 0.5 px/m, and the side docks wide enough for what they
// hold at 1366×768: no cut button texts, resident names or start room; File > Open fits too.

#include "../studiotestsupport.h"

#include "canvas/floorscene.h"
#include "canvas/floorview.h"
#include "editing/editordocument.h"
#include "homesession.h"
#include "language.h"
#include "mainwindow.h"
#include "tools/abstracttool.h"

#include <QAbstractButton>
#include <QDockWidget>
#include <QListWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::ui;

class TestFirstView : public QObject
{
    Q_OBJECT

    QTemporaryDir m_home;

    /// The floor's rectangle on the canvas, in viewport pixels.
    static QRect floorOnCanvas(MainWindow &w)
    {
        return w.view()->mapFromScene(w.scene()->floorBounds()).boundingRect();
    }
    static void verifyFitted(MainWindow &w)
    {
        const QRect floor = floorOnCanvas(w);
        const QRect canvas = w.view()->viewport()->rect();
        QVERIFY2(canvas.contains(floor), "part of the floor is off the canvas");
        QVERIFY2(floor.width() > canvas.width() * 0.8 || floor.height() > canvas.height() * 0.8,
                 qPrintable(QStringLiteral("the floor takes %1×%2 px of a %3×%4 canvas at %5 px/m")
                                .arg(floor.width()).arg(floor.height()).arg(canvas.width()).arg(canvas.height())
                                .arg(w.view()->pixelsPerMetre())));
    }
    /// Every button in the dock shows its whole text, every list row its whole line.
    static void verifyNothingCut(QDockWidget *dock)
    {
        QVERIFY(dock);
        dock->raise();
        QTest::qWait(30);
        auto *area = qobject_cast<QScrollArea *>(dock->widget());
        QVERIFY(area && area->widget());
        QVERIFY2(area->horizontalScrollBar()->maximum() == 0, qPrintable(dock->objectName()));
        for (QAbstractButton *b : area->widget()->findChildren<QAbstractButton *>())
            if (b->isVisibleTo(area->widget()) && !b->text().isEmpty())
                QVERIFY2(b->width() >= b->sizeHint().width(),
                         qPrintable(QStringLiteral("%1: \"%2\" %3 px of %4").arg(dock->objectName(), b->text())
                                        .arg(b->width()).arg(b->sizeHint().width())));
        for (QListWidget *list : area->widget()->findChildren<QListWidget *>()) {
            if (!list->isVisibleTo(area->widget()))
                continue;
            for (int i = 0; i < list->count(); ++i) {
                const QRect row = list->visualItemRect(list->item(i));
                const int text = list->fontMetrics().horizontalAdvance(list->item(i)->text());
                // the check box and the margins take about two lines' height
                QVERIFY2(text + 2 * list->fontMetrics().height() <= list->viewport()->width(),
                         qPrintable(QStringLiteral("%1: \"%2\" needs %3 px, the row is %4 px")
                                        .arg(dock->objectName(), list->item(i)->text()).arg(text).arg(row.width())));
            }
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_home.isValid());
        // A new user: an empty HOME, no settings, no database.
        qputenv("HOME", QFile::encodeName(m_home.path()));
        qputenv("XDG_DATA_HOME", QFile::encodeName(m_home.filePath(QStringLiteral(".local/share"))));
        qputenv("XDG_CONFIG_HOME", QFile::encodeName(m_home.filePath(QStringLiteral(".config"))));
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_home.filePath(QStringLiteral("settings")));
        QCoreApplication::setOrganizationName(QStringLiteral("M-USB-test"));
        QCoreApplication::setApplicationName(QStringLiteral("firstview-test"));
    }
    void init() { QSettings().clear(); }

    void freshStartIsFittedAndTheDocksShowTheirContent_data() { test::addLanguageRows(); }

    // As app/studio/main.cpp does it: the home is opened before the window is shown.
    void freshStartIsFittedAndTheDocksShowTheirContent()
    {
        QFETCH(QString, language);
        QCOMPARE(test::useLanguage(language), language);
        MainWindow w;
        w.setInteractive(false);
        w.resize(1366, 768);
        QVERIFY(!w.restoreSession()); // nothing to reopen: the default home
        QVERIFY(!w.document()->home().regions.empty());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(50);
        QVERIFY(w.grab().save(test::shotsDir() + QStringLiteral("/firstview-%1-1366x768.png").arg(language)));
        verifyFitted(w);
        QVERIFY2(w.view()->pixelsPerMetre() > 2, qPrintable(QString::number(w.view()->pixelsPerMetre())));
        for (const char *name : {"SearchDock", "PropertiesDock"}) {
            auto *dock = w.findChild<QDockWidget *>(QLatin1String(name));
            QVERIFY2(dock && dock->width() >= 300, qPrintable(QStringLiteral("%1 %2 px").arg(name).arg(dock ? dock->width() : 0)));
        }
        verifyNothingCut(w.findChild<QDockWidget *>(QStringLiteral("ResidentsDock")));
        verifyNothingCut(w.findChild<QDockWidget *>(QStringLiteral("SearchDock")));
        // A one-level home has no overview of levels, also when it was opened before the window
        // was shown (it had an "All levels" tab).
        auto *overview = w.findChild<QDockWidget *>(QStringLiteral("LevelOverviewDock"));
        QVERIFY(overview);
        QVERIFY(!overview->isVisible());
        // The canvas stays fitted as the window changes size, until the user zooms.
        w.resize(1600, 1000);
        QTest::qWait(50);
        verifyFitted(w);
        Language::setChosen(QString());
    }

    // File > Open (and every other way a home arrives) shows it whole, whatever the view was.
    void openingAHomeFitsIt()
    {
        auto w = test::shownWindow(QSize(1366, 768));
        w->view()->setPixelsPerMetre(0.5);
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/synthetic-32.json")));
        QTest::qWait(30);
        verifyFitted(*w);
        // a zoom of the user's own is kept when the window is resized
        w->view()->zoomBy(2, w->view()->viewport()->rect().center());
        const double zoomed = w->view()->pixelsPerMetre();
        w->resize(1200, 700);
        QTest::qWait(30);
        QCOMPARE(w->view()->pixelsPerMetre(), zoomed);
    }
};

QTEST_MAIN(TestFirstView)
#include "tst_firstview.moc"
