// The search form in the studio's window at 1366×768 (issue 29, items 2 and 6): however many
// warnings the plan has, Start and Deadline keep their rows and every warning can be read
// (the warnings scroll); and a plan that ends in a long rest says why on the panel, as
// `musb plan` does.

#include "../studiotestsupport.h"

#include "document/plansequence.h"
#include "editing/editordocument.h"
#include "homesession.h"
#include "language.h"
#include "localeformat.h"
#include "mainwindow.h"
#include "preview/previewcontroller.h"
#include "preview/searchpanel.h"
#include "tools/abstracttool.h"

#include <QDockWidget>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTimeEdit>
#include <QTest>

using namespace musb;
using namespace musb::ui;

class TestSearchForm : public QObject
{
    Q_OBJECT

    std::unique_ptr<MainWindow> m_window;

    bool planned() { return QTest::qWaitFor([&] { return !m_window->preview()->isPlanning(); }, 20000); }

    /// The default home with `count` rooms far off the floor, each without a doorway: a warning each.
    static doc::HomeDocument withLooseRooms(doc::HomeDocument d, int count)
    {
        const auto cls = std::find_if(d.home.classes.begin(), d.home.classes.end(),
                                      [](const RoomClass &c) { return !c.isPrivate; });
        for (int i = 0; i < count; ++i) {
            Region r;
            r.id = "loose-" + std::to_string(i);
            r.name = "Loose room " + std::to_string(i);
            r.classId = cls->id;
            const double x = 200 + 10 * i;
            r.polygon.outer() = {{x, 0}, {x, 4}, {x + 4, 4}, {x + 4, 0}, {x, 0}};
            d.home.regions.push_back(r);
        }
        return d;
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void cleanup()
    {
        m_window.reset();
        Language::setChosen(QString());
    }

    void warningsNeverTakeTheFormsRoom_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<int>("warnings");
        QTest::newRow("en, 0") << QStringLiteral("en") << 0;
        QTest::newRow("en, 3") << QStringLiteral("en") << 3;
        QTest::newRow("en, 6") << QStringLiteral("en") << 6;
        QTest::newRow("de, 6") << QStringLiteral("de") << 6;
    }

    void warningsNeverTakeTheFormsRoom()
    {
        QFETCH(QString, language);
        QFETCH(int, warnings);
        QCOMPARE(test::useLanguage(language), language);
        m_window = test::shownWindow(QSize(1366, 768));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        m_window->document()->reset(withLooseRooms(m_window->document()->document(), warnings),
                                    m_window->document()->filePath());
        m_window->preview()->setQuery(test::mondayQuery({"r03", "r07", "r12"}, 60));
        QVERIFY(planned());
        QVERIFY(m_window->preview()->current()->hasPlan());
        QVERIFY(int(m_window->preview()->current()->issues.size()) >= warnings);
        m_window->findChild<QDockWidget *>(QStringLiteral("SearchDock"))->raise();
        QTest::qWait(50);
        QVERIFY(m_window->grab().save(test::shotsDir() + QStringLiteral("/searchform-%1-%2warnings-1366x768.png").arg(language).arg(warnings)));

        SearchPanel *panel = m_window->searchPanel();
        for (const char *name : {"SearchStart", "DeadlineMinutes", "DeadlineTime", "SearchFrom"}) {
            auto *field = panel->findChild<QWidget *>(QLatin1String(name));
            QVERIFY2(field && field->isVisible(), name);
            QVERIFY2(field->height() >= field->minimumSizeHint().height(),
                     qPrintable(QStringLiteral("%1: %2 px of %3").arg(name).arg(field->height()).arg(field->minimumSizeHint().height())));
        }
        // Every warning is there to read: shown, or a scroll away in the status area.
        auto *status = panel->findChild<QLabel *>(QStringLiteral("SearchStatus"));
        auto *area = panel->findChild<QScrollArea *>(QStringLiteral("SearchStatusArea"));
        QVERIFY(status && area);
        const int needed = status->heightForWidth(area->viewport()->width());
        QVERIFY2(area->viewport()->height() + area->verticalScrollBar()->maximum() >= needed,
                 qPrintable(QStringLiteral("%1 px shown, %2 scrollable, %3 needed").arg(area->viewport()->height())
                                .arg(area->verticalScrollBar()->maximum()).arg(needed)));
        QVERIFY(warnings == 0 || status->text().contains(QStringLiteral("Loose room 0"))); // by its name on the floor
        // and the form, the status under it, stays inside the dock
        auto *dockArea = qobject_cast<QScrollArea *>(m_window->findChild<QDockWidget *>(QStringLiteral("SearchDock"))->widget());
        QVERIFY(dockArea);
        QVERIFY2(dockArea->verticalScrollBar()->maximum() == 0, qPrintable(QString::number(dockArea->verticalScrollBar()->maximum())));
    }

    // The README's first plan: its last part is one rest; the panel says it is no giving up.
    void aLongLastRestIsExplained()
    {
        Language::setChosen(QStringLiteral("en"));
        Language::install(*qApp);
        m_window = test::shownWindow(QSize(1366, 768));
        QVERIFY(m_window->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        m_window->preview()->setQuery(test::mondayQuery({"r03", "r07", "r12"}, 60));
        QVERIFY(planned());
        const auto &plan = m_window->preview()->current()->plan;
        QVERIFY(plan);
        const std::optional<Seconds> rest = doc::trailingRest(*plan);
        QVERIFY2(rest, "the README's plan no longer ends in a long rest");
        auto *status = m_window->searchPanel()->findChild<QLabel *>(QStringLiteral("SearchStatus"));
        QTRY_VERIFY2(status->text().contains(QStringLiteral("From %1 the plan rests").arg(localeformat::timeOfDay(*rest))),
                     qPrintable(status->text()));
        QVERIFY(status->text().contains(QStringLiteral("replans after every look")));
        QVERIFY(m_window->grab().save(test::shotsDir() + QStringLiteral("/searchform-rest-en-1366x768.png")));
    }
};

QTEST_MAIN(TestSearchForm)
#include "tst_searchform.moc"
