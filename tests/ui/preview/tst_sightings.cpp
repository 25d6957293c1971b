// Staff sightings in the studio (SPEC §15): "Seen…" on a room's context menu and in the Search
// panel, two clicks and Enter; the preview replans with the sighting; a home from a database keeps
// it there, a home from a file for the session only; the day's list removes one, undoably.

#include "../studiotestsupport.h"

#include "canvas/floorscene.h"
#include "canvas/regionitem.h"
#include "homesession.h"
#include "language.h"
#include "preview/daysightings.h"
#include "preview/previewcontroller.h"
#include "preview/searchpanel.h"
#include "preview/sightingdialog.h"
#include "store/store.h"

#include <QAction>
#include <QComboBox>
#include <QCompleter>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QPushButton>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimeEdit>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>

#include <algorithm>

using namespace musb;
using namespace musb::ui;

class TestSightings : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    PreviewController *preview() const { return m_window->preview(); }
    SearchPanel *panel() const { return m_window->searchPanel(); }
    bool waitShown() { return QTest::qWaitFor([&] { return !preview()->isPlanning(); }, 20000); }

    /// A point inside a room, in map coordinates (its centre if the room is convex).
    QPointF inside(const char *region) const
    {
        const int index = m_window->document()->home().regionIndex(region);
        const QRectF box = m_window->scene()->regionItem(index)->sceneBoundingRect();
        for (int step = 2; step <= 64; step *= 2)
            for (int i = 1; i < step; i += 2)
                for (int j = 1; j < step; j += 2) {
                    const QPointF p(box.left() + box.width() * i / step, box.top() + box.height() * j / step);
                    if (m_window->scene()->regionAt(p) == index)
                        return p;
                }
        return box.center();
    }

    /// Right-click on the room, "Seen…": the dialog it opens.
    SightingDialog *seenOnRoom(const char *region)
    {
        QMenu *menu = m_window->floorMenu(inside(region));
        if (!menu)
            return nullptr;
        QAction *seen = menu->findChild<QAction *>(QStringLiteral("SeenAction"));
        if (!seen)
            return nullptr;
        seen->trigger();
        menu->close();
        return panel()->sightingDialog();
    }

    /// Types into the resident field, then Enter: what the user does after the two clicks.
    static void typeAndEnter(SightingDialog *dialog, const QString &text)
    {
        QLineEdit *edit = dialog->residentBox()->lineEdit();
        QTest::keyClicks(edit, text);
        // Enter goes where the user's key would: to the completer's popup.
        QWidget *popup = dialog->residentBox()->completer()->popup();
        QVERIFY(popup->isVisible()); // the type-ahead offers the residents the text fits
        QTest::keyClick(popup, Qt::Key_Return);
    }

    /// The rooms the plan searches, in order.
    static std::vector<std::string> searched(const SnapshotPtr &s)
    {
        std::vector<std::string> rooms;
        for (const PlannedAction &a : s->plan->actions)
            if (a.kind == ActionKind::Search && a.phase == 0)
                rooms.push_back(s->pre->floor().regionId(a.region));
        return rooms;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_window = test::shownWindow(QSize(1366, 768));
    }

    void aSightingInTheDialogChangesThePlan()
    {
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        QVERIFY(!m_window->daySightings()->isKept());
        preview()->setQuery(test::mondayQuery({"r13", "r25"}, 45));
        QVERIFY(waitShown());
        QVERIFY(preview()->current()->hasPlan());
        const SnapshotPtr before = preview()->current();

        SightingDialog *dialog = seenOnRoom("garden");
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QCOMPARE(dialog->regionBox()->currentData().toString(), QStringLiteral("garden")); // the room clicked
        QCOMPARE(dialog->timeEdit()->time(), QTime(13, 30));                                // the preview's time
        QVERIFY(dialog->findChild<QLabel *>(QStringLiteral("notKept"))); // a file keeps nothing: it says so
        QVERIFY(!dialog->sighting());
        dialog->timeEdit()->setTime(QTime(13, 25));
        typeAndEnter(dialog, QStringLiteral("charles"));
        QTRY_VERIFY(!dialog->isVisible());

        const std::vector<Detection> expected{{"r13", "garden", 13 * 3600 + 25 * 60, DetectionSource::Staff}};
        QCOMPARE(m_window->daySightings()->detections(), expected);
        QCOMPARE(preview()->query().seen, expected);
        QVERIFY(waitShown());
        const SnapshotPtr after = preview()->current();
        QVERIFY(after->generation > before->generation);
        QVERIFY(after->hasPlan());
        QCOMPARE(after->query.seen, expected);
        // Charles seen in the garden five minutes ago: the plan goes there first.
        const std::vector<std::string> was = searched(before), now = searched(after);
        const auto text = [](const std::vector<std::string> &rooms) {
            std::string t;
            for (const std::string &r : rooms)
                t += r + ' ';
            return t;
        };
        qInfo("searched before: %s; after the sighting: %s", text(was).c_str(), text(now).c_str());
        QVERIFY(!now.empty());
        QCOMPARE(now.front(), std::string("garden"));
        QVERIFY(was != now);

        // The list shows who, where, when and by whom.
        QTreeWidget *list = panel()->sightingList();
        QCOMPARE(list->topLevelItemCount(), 1);
        QCOMPARE(list->topLevelItem(0)->text(1), QStringLiteral("Charles Baker"));
        QCOMPARE(list->topLevelItem(0)->text(2), QStringLiteral("Garden"));
        QCOMPARE(list->topLevelItem(0)->text(3), QStringLiteral("staff"));
        QVERIFY(m_window->document()->undoStack()->count() == 0); // not an edit of the home
        QVERIFY(!m_window->document()->isModified());
    }

    void aSightingIsKeptInTheHomesDatabaseAndRemovedUndoably()
    {
        const QString db = m_dir.filePath(QStringLiteral("home.sqlite"));
        const doc::HomeDocument document = *doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")).document;
        const QString name = QString::fromStdString(document.home.name);
        {
            store::Store store(db, store::OpenOptions{true, {}, true});
            store.setRetentionDays(36500); // the test's Monday of 2024
            store.importHome(document);
        }
        QVERIFY(m_window->session()->openDatabase(db, QString(), name));
        DaySightings *sightings = m_window->daySightings();
        QVERIFY(sightings->isKept());
        QVERIFY(sightings->detections().empty()); // the file's session sighting stayed with the file
        preview()->setQuery(test::mondayQuery({"r13", "r25"}, 45));
        QVERIFY(waitShown());

        // The panel's button: the selected room, else where the robot starts.
        m_window->scene()->setSelection({QStringLiteral("tv")}, {});
        panel()->seenButton()->click();
        SightingDialog *dialog = panel()->sightingDialog();
        QVERIFY(dialog && dialog->isVisible());
        QCOMPARE(dialog->regionBox()->currentData().toString(), QStringLiteral("tv"));
        QVERIFY(!dialog->findChild<QLabel *>(QStringLiteral("notKept")));
        typeAndEnter(dialog, QStringLiteral("yvonne"));
        QTRY_VERIFY(!dialog->isVisible());
        const Detection seen{"r25", "tv", 13.5 * 3600, DetectionSource::Staff};
        const Date day = test::mondayQuery({}, 1).date;
        const auto stored = [&] { return m_window->session()->store()->detections(name, day); };
        QCOMPARE(stored(), std::vector<Detection>{seen});
        QCOMPARE(preview()->query().seen, std::vector<Detection>{seen});
        // A query set from elsewhere (a search restored at start) still plans with the day's.
        preview()->setQuery(test::mondayQuery({"r13"}, 30));
        QCOMPARE(preview()->query().seen, std::vector<Detection>{seen});
        preview()->setQuery(test::mondayQuery({"r13", "r25"}, 45));

        // Removed from the list, and back with undo.
        QTreeWidget *list = panel()->sightingList();
        QCOMPARE(list->topLevelItemCount(), 1);
        list->setCurrentItem(list->topLevelItem(0));
        QVERIFY(panel()->removeSightingButton()->isEnabled());
        panel()->removeSightingButton()->click();
        QVERIFY(stored().empty());
        QCOMPARE(list->topLevelItemCount(), 0);
        QVERIFY(preview()->query().seen.empty());
        QUndoStack *undo = sightings->undoStack();
        QCOMPARE(undo->count(), 2); // recorded, removed
        auto *undoButton = panel()->findChild<QToolButton *>(QStringLiteral("UndoSighting"));
        QVERIFY(undoButton && undoButton->isEnabled());
        QVERIFY(undoButton->toolTip().contains(QStringLiteral("Yvonne Taylor")));
        undoButton->click();
        QCOMPARE(stored(), std::vector<Detection>{seen});
        QCOMPARE(list->topLevelItemCount(), 1);
        QCOMPARE(preview()->query().seen, std::vector<Detection>{seen});
        undo->undo(); // the recording itself
        QVERIFY(stored().empty());
        undo->redo();
        QCOMPARE(stored(), std::vector<Detection>{seen});

        // Another day lists that day's; the robot's detections are listed as the robot's.
        {
            store::Store store(db);
            store.addDetections(name, day, {{"r01", "dining", 12 * 3600}});
        }
        Query other = preview()->query();
        other.date = Date{2024, 3, 5};
        preview()->setQuery(other);
        QCOMPARE(list->topLevelItemCount(), 0);
        other.date = day;
        preview()->setQuery(other);
        QCOMPARE(list->topLevelItemCount(), 2);
        QCOMPARE(list->topLevelItem(0)->text(3), QStringLiteral("robot"));
        QCOMPARE(list->topLevelItem(1)->text(3), QStringLiteral("staff"));

        // Recorded, then taken back, elsewhere (another workstation, `musb detect`): the list and
        // the preview follow within the poll.
        sightings->setPollInterval(50);
        const Detection elsewhere{"r13", "garden", 13.6 * 3600, DetectionSource::Staff};
        const auto planned = [&] {
            const std::vector<Detection> &seen = preview()->query().seen;
            return std::find(seen.begin(), seen.end(), elsewhere) != seen.end();
        };
        {
            store::Store store(db);
            store.addDetections(name, day, {elsewhere});
        }
        QTRY_COMPARE(list->topLevelItemCount(), 3);
        QVERIFY(planned());
        {
            store::Store store(db);
            QVERIFY(store.removeDetection(name, day, elsewhere));
        }
        QTRY_COMPARE(list->topLevelItemCount(), 2);
        QVERIFY(!planned());
        sightings->setPollInterval(5000);
    }

    void enterRecordsWithoutThePopupToo()
    {
        SightingDialog *dialog = seenOnRoom("dining");
        QVERIFY(dialog);
        dialog->residentBox()->setEditText(QStringLiteral("r02")); // an id, as typed and the popup closed
        QVERIFY(!dialog->residentBox()->completer()->popup()->isVisible());
        const std::size_t before = m_window->daySightings()->detections().size();
        QTest::keyClick(dialog->residentBox()->lineEdit(), Qt::Key_Return);
        QTRY_VERIFY(!dialog->isVisible());
        QCOMPARE(m_window->daySightings()->detections().size(), before + 1);
        QCOMPARE(m_window->daySightings()->undoStack()->undoText(), QStringLiteral("Record sighting of Rudolf Brown"));
        m_window->daySightings()->undoStack()->undo();
        QCOMPARE(m_window->daySightings()->detections().size(), before);
    }

    void screenshots()
    {
        QVERIFY(waitShown());
        auto *lists = panel()->findChild<QTabWidget *>(QStringLiteral("SearchLists"));
        QVERIFY(lists);
        QCOMPARE(lists->tabText(1), QStringLiteral("Sightings (2)"));
        lists->setCurrentIndex(1);
        m_window->grab().save(test::shotsDir() + QStringLiteral("/sightings-panel.png"));
        lists->setCurrentIndex(0);
        SightingDialog *dialog = seenOnRoom("garden");
        QVERIFY(dialog);
        QTest::keyClicks(dialog->residentBox()->lineEdit(), QStringLiteral("ba"));
        QTest::qWait(100);
        // The dialog is a window of its own: drawn over the studio where it opens, as a user sees it.
        QPixmap shot = m_window->grab();
        const QPixmap box = dialog->grab();
        QPainter(&shot).drawPixmap(QRect(QPoint((shot.width() - box.width()) / 2, (shot.height() - box.height()) / 2), box.size()), box);
        shot.save(test::shotsDir() + QStringLiteral("/sightings-window.png"));
        box.save(test::shotsDir() + QStringLiteral("/sightings-dialog.png"));
        dialog->reject();
    }

    void inGerman()
    {
        // The German words must fit the dialog and the Sightings tab at 1366×768 too.
        m_window.reset();
        Language::setChosen(QStringLiteral("de"));
        QCOMPARE(Language::install(*qApp), QStringLiteral("de"));
        m_window = test::shownWindow(QSize(1366, 768));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        preview()->setQuery(test::mondayQuery({"r13", "r25"}, 45));
        QVERIFY(waitShown());
        QVERIFY(m_window->daySightings()->record({"r13", "garden", 13 * 3600 + 25 * 60, DetectionSource::Staff}));
        QCOMPARE(panel()->sightingList()->topLevelItem(0)->text(3), QStringLiteral("Personal"));
        auto *lists = panel()->findChild<QTabWidget *>(QStringLiteral("SearchLists"));
        lists->setCurrentIndex(1);
        SightingDialog *dialog = seenOnRoom("tv");
        QVERIFY(dialog);
        QCOMPARE(dialog->windowTitle(), QStringLiteral("Vom Personal gesehen"));
        QTest::qWait(100); // the layouts settle, as they have before a user looks
        QPixmap shot = m_window->grab();
        const QPixmap box = dialog->grab();
        QPainter(&shot).drawPixmap(QRect(QPoint((shot.width() - box.width()) / 2, (shot.height() - box.height()) / 2), box.size()), box);
        shot.save(test::shotsDir() + QStringLiteral("/sightings-window-de.png"));
        dialog->reject();
        Language::setChosen(QStringLiteral("en"));
        Language::install(*qApp);
    }

    void cleanupTestCase() { m_window.reset(); }
};

QTEST_MAIN(TestSightings)
#include "tst_sightings.moc"
