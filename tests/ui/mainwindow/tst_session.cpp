// Restarting without a file (issue 15, item 4): the studio reopens the file the user had open
// last (or the database's home) together with the last search — whom, when, from where, and
// whether the deadline was "after N min" or "at HH:MM".

#include "autosaver.h"
#include "editing/editordocument.h"
#include "homesession.h"
#include "mainwindow.h"
#include "../studiotestsupport.h"
#include "preview/previewcontroller.h"
#include "preview/searchpanel.h"
#include "studiosession.h"

#include <QComboBox>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimeEdit>
#include <QTest>

using namespace musb;
using namespace musb::ui;

class TestSession : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    std::unique_ptr<MainWindow> newWindow() { return test::shownWindow(QSize(1366, 768)); }
    template <class T> static T *child(MainWindow &w, const char *name)
    {
        T *c = w.searchPanel()->findChild<T *>(QLatin1String(name));
        if (!c)
            qFatal("no %s", name);
        return c;
    }
    QString copyOfDefaultHome(const QString &name)
    {
        const QString path = m_dir.filePath(name);
        QFile::remove(path);
        if (!QFile::copy(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"), path))
            qWarning("cannot copy the default home");
        return path;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(QStringLiteral("settings")));
        QCoreApplication::setOrganizationName(QStringLiteral("M-USB-test"));
        QCoreApplication::setApplicationName(QStringLiteral("session-test"));
        QSettings().clear();
    }

    void reopensTheLastFileWithTheLastSearch_data()
    {
        QTest::addColumn<bool>("afterMinutes");
        QTest::newRow("after 40 min") << true;
        QTest::newRow("at 15:00") << false;
    }

    void reopensTheLastFileWithTheLastSearch()
    {
        QFETCH(bool, afterMinutes);
        const QString path = copyOfDefaultHome(QStringLiteral("our-home.json"));
        Query saved;
        {
            auto w = newWindow();
            QVERIFY(w->session()->openFile(path));
            w->searchPanel()->setResidents({QStringLiteral("r07"), QStringLiteral("r03")});
            child<QTimeEdit>(*w, "SearchStart")->setTime(QTime(14, 10));
            if (afterMinutes) {
                QTest::mouseClick(child<QRadioButton>(*w, "DeadlineAfter"), Qt::LeftButton);
                child<QSpinBox>(*w, "DeadlineMinutes")->setValue(40);
            } else {
                QTest::mouseClick(child<QRadioButton>(*w, "DeadlineAt"), Qt::LeftButton);
                child<QTimeEdit>(*w, "DeadlineTime")->setTime(QTime(15, 0));
            }
            auto *from = child<QComboBox>(*w, "SearchFrom");
            from->setCurrentIndex(from->findData(QStringLiteral("dining")));
            saved = w->preview()->query();
            QCOMPARE(saved.from, std::string("dining"));
            QVERIFY(w->close());
        }
        auto w = newWindow();
        QVERIFY(w->restoreSession());
        QCOMPARE(w->document()->filePath(), QFileInfo(path).absoluteFilePath());
        const Query &q = w->preview()->query();
        QCOMPARE(q.find, (std::vector<std::string>{"r07", "r03"}));
        QCOMPARE(q.start, 14 * 3600 + 600.0);
        QCOMPARE(q.deadline, afterMinutes ? q.start + 40 * 60 : 15 * 3600.0);
        QCOMPARE(q.from, std::string("dining"));
        QCOMPARE(q.date.toString(), saved.date.toString());
        QCOMPARE(w->searchPanel()->checkedResidents(), (QStringList{QStringLiteral("r07"), QStringLiteral("r03")}));
        QCOMPARE(w->searchPanel()->deadlineMode(),
                 afterMinutes ? SearchPanel::DeadlineMode::AfterMinutes : SearchPanel::DeadlineMode::AtTime);
        // and the mode still works as chosen after the restart
        child<QTimeEdit>(*w, "SearchStart")->setTime(QTime(14, 30));
        QCOMPARE(w->preview()->query().deadline, afterMinutes ? 14.5 * 3600 + 40 * 60 : 15 * 3600.0);
        QVERIFY(w->close());
    }

    // The file saved last counts, not only the one opened.
    void reopensTheFileSavedLast()
    {
        const QString opened = copyOfDefaultHome(QStringLiteral("opened.json"));
        const QString saved = m_dir.filePath(QStringLiteral("saved-as.json"));
        {
            auto w = newWindow();
            QVERIFY(w->session()->openFile(opened));
            QVERIFY(w->session()->saveToFile(saved));
            QVERIFY(w->close());
        }
        auto w = newWindow();
        QVERIFY(w->restoreSession());
        QCOMPARE(w->document()->filePath(), QFileInfo(saved).absoluteFilePath());
    }

    // A file that is gone: the studio opens the default home and says nothing was lost in it.
    void aVanishedFileFallsBackToTheDefault()
    {
        const QString path = copyOfDefaultHome(QStringLiteral("gone.json"));
        StudioSession::rememberFile(path);
        QVERIFY(QFile::remove(path));
        auto w = newWindow();
        QVERIFY(!w->restoreSession());
        QVERIFY(!w->document()->home().regions.empty());
    }

    // Issue 29, item 3: quit cleanly with a search, restart, draw a room, the autosave, a crash,
    // restart and Open: the room and the search both come back.
    void recoveryRestoresTheSearch()
    {
        const QString path = copyOfDefaultHome(QStringLiteral("recovered.json"));
        for (const Autosaver::Recovery &r : Autosaver::leftOver())
            Autosaver::remove(r);
        {
            auto w = newWindow();
            QVERIFY(w->session()->openFile(path));
            w->searchPanel()->setResidents({QStringLiteral("r07"), QStringLiteral("r03")});
            child<QTimeEdit>(*w, "SearchStart")->setTime(QTime(14, 10));
            QVERIFY(w->close());
        }
        {
            auto w = newWindow(); // the session that crashes: autosaved, never closed
            QVERIFY(w->restoreSession());
            doc::HomeDocument drawn = w->document()->document();
            Region room = drawn.home.regions.front();
            room.id = "drawn-room";
            room.name = "Drawn room";
            drawn.home.regions.push_back(room);
            w->document()->reset(std::move(drawn), path);
            w->document()->markUnsaved();
            Autosaver saver(w->document());
            saver.setSourcePath(path);
            QVERIFY(saver.writeNow());
        }
        QVERIFY(!Autosaver::leftOver().empty());
        auto w = newWindow();
        w->setInteractive(true);
        bool answered = false;
        QTimer::singleShot(0, this, [&] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (box && box->button(QMessageBox::Open)) {
                answered = true;
                box->button(QMessageBox::Open)->click();
            }
        });
        QVERIFY(w->offerRecovery());
        w->setInteractive(false);
        QVERIFY(answered);
        QVERIFY(w->document()->regionIndex(QStringLiteral("drawn-room")) >= 0);
        const Query &q = w->preview()->query();
        QCOMPARE(q.find, (std::vector<std::string>{"r07", "r03"}));
        QCOMPARE(q.start, 14 * 3600 + 600.0);
        QCOMPARE(w->searchPanel()->checkedResidents(), (QStringList{QStringLiteral("r07"), QStringLiteral("r03")}));
        w->session()->closed();
    }

    // Settings are input: a broken search entry is ignored.
    void aBrokenSearchIsIgnored()
    {
        QSettings().setValue(QStringLiteral("session/search/start"), QStringLiteral("soon"));
        QVERIFY(!StudioSession::lastSearch());
    }
};

QTEST_MAIN(TestSession)
#include "tst_session.moc"
