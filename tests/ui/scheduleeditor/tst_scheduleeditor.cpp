// The schedule editor driven like a user: blocks dragged on the timeline, edges resized, table
// cells edited, overlaps refused with the reason, items copied to other residents.

#include "../studiotesthomes.h"

#include "editing/editordocument.h"
#include "panels/scheduleeditor.h"
#include "panels/timelinewidget.h"

#include <QSignalSpy>
#include <QTableWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>

using namespace musb;
using namespace musb::ui;

namespace {
constexpr double kHour = 3600;

ScheduleItem item(double start, double end, const char *title, bool available = true)
{
    ScheduleItem i;
    i.start = start;
    i.end = end;
    i.region = "b";
    i.title = title;
    i.available = available;
    return i;
}

/// Alice: Breakfast 08:00–09:00 daily, Bingo 16:00–17:00 daily, Physio 11:00–12:00 on Mondays
/// (not to be disturbed). Bob: Lunch 12:00–13:00 daily.
doc::HomeDocument scheduledHome()
{
    doc::HomeDocument d = test::twoRooms();
    d.home.regions[1].name = "Lounge"; // "b"
    auto &alice = d.home.residents[0];
    alice.schedule = {item(8 * kHour, 9 * kHour, "Breakfast"), item(16 * kHour, 17 * kHour, "Bingo")};
    ScheduleItem physio = item(11 * kHour, 12 * kHour, "Physio", false);
    physio.days = {Weekday::Mon};
    alice.schedule.push_back(physio);
    Resident bob;
    bob.id = "r02";
    bob.name = "Bob";
    bob.schedule = {item(12 * kHour, 13 * kHour, "Lunch")};
    d.home.residents.push_back(bob);
    return d;
}

const Date kMonday{2026, 3, 2};
const Date kTuesday{2026, 3, 3};
} // namespace

class TestScheduleEditor : public QObject
{
    Q_OBJECT

    std::unique_ptr<doc::EditorDocument> m_doc;
    std::unique_ptr<ScheduleEditor> m_editor;
    TimelineWidget *timeline() const { return m_editor->timeline(); }
    const Resident &alice() const { return m_doc->home().residents[0]; }
    QPoint at(double t) const { return QPoint(timeline()->xForTime(t), timeline()->blockY()); }

    void dragTime(double from, double to, bool release = true)
    {
        QTest::mousePress(timeline(), Qt::LeftButton, {}, at(from));
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(timeline(), at(from + (to - from) * i / 4));
        if (release)
            QTest::mouseRelease(timeline(), Qt::LeftButton, {}, at(to));
    }

private slots:
    void init()
    {
        m_doc = std::make_unique<doc::EditorDocument>();
        m_doc->reset(scheduledHome());
        m_editor = std::make_unique<ScheduleEditor>(m_doc.get());
        m_editor->resize(1000, 400);
        m_editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_editor.get()));
        m_editor->setDate(kMonday);
        m_editor->setResident(0);
    }

    void cleanup()
    {
        m_editor.reset();
        m_doc.reset();
    }

    // Issue 15, item 8: the whole day, not only 06:00–22:00; an item at night is drawn and can
    // be dragged, and the timeline opens scrolled to the working day.
    void timelineShowsTheWholeDay()
    {
        QVERIFY(m_editor->addItem(item(22.5 * kHour, 23.5 * kHour, "Night round")));
        QVERIFY(m_editor->addItem(item(5 * kHour, 5.5 * kHour, "Early wash")));
        QCOMPARE(timeline()->timeForX(timeline()->xForTime(0)), 0.0);
        QVERIFY(timeline()->xForTime(0) >= 0);
        QVERIFY(timeline()->xForTime(24 * kHour) <= timeline()->width());
        const int night = int(alice().schedule.size()) - 2;
        QCOMPARE(timeline()->itemAt(at(23 * kHour)), night);
        QCOMPARE(timeline()->itemAt(at(5.25 * kHour)), night + 1);
        dragTime(23 * kHour, 23.25 * kHour);
        QCOMPARE(alice().schedule[size_t(night)].start, 22.75 * kHour);
        // scrolled so that 06:00 is at the left edge, the hours before a scroll away
        auto *scroll = m_editor->findChild<QScrollArea *>();
        QVERIFY(scroll);
        QVERIFY(scroll->horizontalScrollBar()->maximum() > 0);
        QVERIFY(scroll->horizontalScrollBar()->value() > 0);
        QVERIFY(std::abs(scroll->horizontalScrollBar()->value() - timeline()->xForTime(6 * kHour)) < 20);
    }

    // A 30-minute block is too narrow for its words: the tooltip names the item, its times, its
    // room and whether she may be disturbed.
    void blockTooltipSaysWhatTheBlockCannot()
    {
        const QString physio = timeline()->toolTipAt(at(11.5 * kHour));
        QVERIFY2(physio.contains(QStringLiteral("Physio")), qPrintable(physio));
        QVERIFY2(physio.contains(QStringLiteral("11:00–12:00 in Lounge")), qPrintable(physio)); // the room's name, not "b"
        QVERIFY2(physio.contains(QStringLiteral("not to be disturbed")), qPrintable(physio));
        const QString breakfast = timeline()->toolTipAt(at(8.5 * kHour));
        QVERIFY2(breakfast.startsWith(QStringLiteral("Breakfast\n08:00–09:00")), qPrintable(breakfast));
        QVERIFY2(breakfast.endsWith(QStringLiteral("may be disturbed")), qPrintable(breakfast));
        QVERIFY(timeline()->toolTipAt(at(10 * kHour)).isEmpty()); // between items
        m_editor->setDate(kTuesday); // Physio is on Mondays only
        QVERIFY(timeline()->toolTipAt(at(11.5 * kHour)).isEmpty());
    }

    void dragMovesOnFiveMinuteGrid()
    {
        dragTime(8.5 * kHour, 9.5 * kHour + 70); // one hour and 70 s: the grid takes it to 1 h
        QCOMPARE(alice().schedule[0].start, 9 * kHour);
        QCOMPARE(alice().schedule[0].end, 10 * kHour);
        QCOMPARE(m_doc->undoStack()->index(), 1); // one drag, one step
        m_doc->undoStack()->undo();
        QCOMPARE(alice().schedule[0].start, 8 * kHour);
    }

    void dragResizesEnd()
    {
        dragTime(9 * kHour - 100, 9.5 * kHour - 100); // grabbed at the right edge
        QCOMPARE(alice().schedule[0].start, 8 * kHour);
        QCOMPARE(alice().schedule[0].end, 9.5 * kHour);
        QCOMPARE(m_doc->undoStack()->index(), 1);
    }

    void overlapIsRefusedWithReason()
    {
        QSignalSpy refused(m_editor.get(), &ScheduleEditor::message);
        dragTime(8.5 * kHour, 16.5 * kHour); // Breakfast onto Bingo
        QCOMPARE(alice().schedule[0].start, 14 * kHour); // the last step that fitted: 14:00–15:00
        QVERIFY(refused.count() >= 1);
        const QString reason = refused.last().at(0).toString();
        QVERIFY2(reason.contains(QStringLiteral("Bingo")), qPrintable(reason));
        QVERIFY2(reason.contains(QStringLiteral("16:00")), qPrintable(reason));

        QVERIFY(!m_editor->addItem(item(16.5 * kHour, 18 * kHour, "Tea")));
        QCOMPARE(alice().schedule.size(), size_t(3));
    }

    void weekdayItemsOnlyClashOnTheirDays()
    {
        // Physio is on Mondays only: a Tuesday-only item at the same time fits, a daily one not.
        ScheduleItem tuesday = item(11 * kHour, 12 * kHour, "Walk");
        tuesday.days = {Weekday::Tue};
        QVERIFY(m_editor->addItem(tuesday));
        QVERIFY(!m_editor->addItem(item(11.5 * kHour, 12.5 * kHour, "Daily walk")));
        ScheduleItem dated = item(11 * kHour, 11.5 * kHour, "Dentist");
        dated.date = kTuesday; // a Tuesday: clashes with Walk, not with Physio
        QVERIFY(!m_editor->addItem(dated));
        dated.date = Date{2026, 3, 4};
        QVERIFY(m_editor->addItem(dated));
    }

    void escAbortsDrag()
    {
        dragTime(8.5 * kHour, 10 * kHour, false);
        QCOMPARE(alice().schedule[0].start, 9.5 * kHour);
        QTest::keyClick(timeline(), Qt::Key_Escape);
        QTest::mouseRelease(timeline(), Qt::LeftButton, {}, at(10 * kHour));
        QCOMPARE(alice().schedule[0].start, 8 * kHour);
        QCOMPARE(m_doc->undoStack()->count(), 0);
    }

    void tableEditsChangeTheModel()
    {
        QTableWidget *table = m_editor->table();
        QCOMPARE(table->rowCount(), 3);
        // Rows are sorted by start: Breakfast, Physio, Bingo.
        QCOMPARE(table->item(0, ScheduleEditor::Title)->text(), QStringLiteral("Breakfast"));
        table->item(0, ScheduleEditor::End)->setText(QStringLiteral("09:30"));
        QCOMPARE(alice().schedule[0].end, 9.5 * kHour);
        table->item(2, ScheduleEditor::Start)->setText(QStringLiteral("08:30")); // Bingo into Breakfast
        QCOMPARE(alice().schedule[1].start, 16 * kHour);                         // refused
        QCOMPARE(m_doc->undoStack()->index(), 1);
    }

    void copyToOtherResidents()
    {
        // Breakfast and Bingo to Bob: both fit. Then Physio to Bob clashes with nothing (11–12),
        // but a second copy of Breakfast does.
        QStringList refused = m_editor->copyItems({0, 1}, {1});
        QVERIFY(refused.isEmpty());
        QCOMPARE(m_doc->home().residents[1].schedule.size(), size_t(3));
        QCOMPARE(m_doc->undoStack()->index(), 1); // one macro
        refused = m_editor->copyItems({0, 2}, {1});
        QCOMPARE(refused.size(), 1);
        QVERIFY(refused.front().contains(QStringLiteral("Breakfast")));
        QCOMPARE(m_doc->home().residents[1].schedule.size(), size_t(4));
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        QCOMPARE(m_doc->home().residents[1].schedule.size(), size_t(1));
    }
};

QTEST_MAIN(TestScheduleEditor)
#include "tst_scheduleeditor.moc"
