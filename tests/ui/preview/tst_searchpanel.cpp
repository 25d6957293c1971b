// The search panel's deadline (issue 15, item 1): the mode the user chose — "after N min" or
// "at HH:MM" — survives every change of the start, and choosing "after" does not flip back.

#include "canvas/floorscene.h"
#include "../studiotestsupport.h"
#include "editing/editordocument.h"
#include "preview/previewcontroller.h"
#include "preview/searchpanel.h"

#include <QRadioButton>
#include <QSpinBox>
#include <QTimeEdit>
#include <QTest>

using namespace musb;
using namespace musb::ui;

class TestSearchPanel : public QObject
{
    Q_OBJECT

    std::unique_ptr<doc::EditorDocument> m_doc;
    std::unique_ptr<FloorScene> m_scene;
    std::unique_ptr<PreviewController> m_preview;
    std::unique_ptr<SearchPanel> m_panel;

    template <class T> T *child(const char *name) const
    {
        T *w = m_panel->findChild<T *>(QLatin1String(name));
        if (!w)
            qFatal("no %s", name);
        return w;
    }
    QTimeEdit *start() const { return child<QTimeEdit>("SearchStart"); }
    QRadioButton *after() const { return child<QRadioButton>("DeadlineAfter"); }
    QRadioButton *at() const { return child<QRadioButton>("DeadlineAt"); }
    QSpinBox *minutes() const { return child<QSpinBox>("DeadlineMinutes"); }
    QTimeEdit *deadline() const { return child<QTimeEdit>("DeadlineTime"); }
    Seconds queryStart() const { return m_preview->query().start; }
    Seconds queryDeadline() const { return m_preview->query().deadline; }

private slots:
    void init()
    {
        m_doc = musb::test::defaultHomeDocument();
        QVERIFY(m_doc);
        m_scene = std::make_unique<FloorScene>(m_doc.get());
        m_preview = std::make_unique<PreviewController>(m_doc.get());
        m_panel = std::make_unique<SearchPanel>(m_preview.get(), m_scene.get());
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel.get()));
        m_panel->setResidents({QStringLiteral("r01")});
        start()->setTime(QTime(13, 30));
    }

    void cleanup()
    {
        m_panel.reset();
        m_preview.reset();
        m_scene.reset();
        m_doc.reset();
    }

    // The reported bug: after 60 min, then the start moves twice; the deadline must follow it.
    void afterMinutesFollowsEveryStartChange()
    {
        QTest::mouseClick(after(), Qt::LeftButton);
        minutes()->setValue(60);
        QVERIFY(after()->isChecked());
        for (const QTime t : {QTime(14, 0), QTime(14, 40), QTime(13, 10), QTime(16, 5)}) {
            start()->setTime(t);
            QVERIFY2(after()->isChecked(), qPrintable(t.toString()));
            QCOMPARE(m_panel->deadlineMode(), SearchPanel::DeadlineMode::AfterMinutes);
            QCOMPARE(queryStart(), t.msecsSinceStartOfDay() / 1000.0);
            QCOMPARE(queryDeadline(), queryStart() + 3600);
            QCOMPARE(minutes()->value(), 60);
            QCOMPARE(deadline()->time(), t.addSecs(3600)); // the other field kept in step
        }
    }

    void atTimeStaysPutWhenTheStartMoves()
    {
        QTest::mouseClick(at(), Qt::LeftButton);
        deadline()->setTime(QTime(16, 0));
        QVERIFY(at()->isChecked());
        for (const QTime t : {QTime(14, 0), QTime(15, 15), QTime(13, 0)}) {
            start()->setTime(t);
            QVERIFY(at()->isChecked());
            QCOMPARE(queryDeadline(), 16 * 3600.0);
            QCOMPARE(minutes()->value(), int(QTime(t).secsTo(QTime(16, 0)) / 60));
        }
    }

    // Clicking "after" once is enough: it neither flips back to "at" nor loses the minutes.
    void clickingAfterDoesNotFlipBack()
    {
        QTest::mouseClick(at(), Qt::LeftButton);
        deadline()->setTime(QTime(14, 15));
        QVERIFY(at()->isChecked());
        QTest::mouseClick(after(), Qt::LeftButton);
        QVERIFY(after()->isChecked());
        QCOMPARE(minutes()->value(), 45);
        start()->setTime(QTime(15, 0));
        QVERIFY(after()->isChecked());
        QCOMPARE(queryDeadline(), 15.75 * 3600);
        // and back: "at" keeps the time the deadline has now
        QTest::mouseClick(at(), Qt::LeftButton);
        QVERIFY(at()->isChecked());
        start()->setTime(QTime(15, 10));
        QVERIFY(at()->isChecked());
        QCOMPARE(queryDeadline(), 15.75 * 3600);
    }

    // A query set from elsewhere (a restored search, the robot panel) keeps the mode too.
    void queryFromOutsideKeepsTheMode()
    {
        QTest::mouseClick(after(), Qt::LeftButton);
        Query q = m_preview->query();
        q.start = 10 * 3600;
        q.deadline = 10.5 * 3600;
        m_preview->setQuery(q);
        QVERIFY(after()->isChecked());
        QCOMPARE(minutes()->value(), 30);
        start()->setTime(QTime(11, 0));
        QCOMPARE(queryDeadline(), 11.5 * 3600);
    }
};

QTEST_MAIN(TestSearchPanel)
#include "tst_searchpanel.moc"
