// The studio's schedule import dialog (issue 16), offscreen: the preview, the mapping fixed in
// place through the dialog's own combo boxes, one undo step, nothing applied before OK.

#include "calendar/calendarmapping.h"
#include "editing/editordocument.h"
#include "document/homefile.h"
#include "schedules/scheduleimportdialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDateEdit>
#include <QSpinBox>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTreeWidget>
#include <QTest>

using namespace musb;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/calendar/");

doc::HomeDocument bareHome()
{
    doc::HomeDocument d = *doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")).document;
    calendar::setTimeZone(d, QStringLiteral("Europe/Berlin"));
    for (Resident &p : d.home.residents)
        p.schedule.clear();
    d.extraScheduleItem.clear();
    return d;
}

/// The samples are of March 2026: cover 2 March to 5 April (the dialog starts at today).
void coverMarch(QDialog &dialog)
{
    dialog.findChild<QDateEdit *>()->setDate(QDate(2026, 3, 2));
    dialog.findChild<QSpinBox *>()->setValue(35);
}

QPushButton *importButton(QDialog &dialog)
{
    return dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
}

/// The region combo of the places table's row for key.
QComboBox *placeCombo(QDialog &dialog, const QString &key)
{
    for (QTableWidget *table : dialog.findChildren<QTableWidget *>())
        if (table->horizontalHeaderItem(3)->text() == u"Region")
            for (int row = 0; row < table->rowCount(); ++row)
                if (table->item(row, 0)->text() == key)
                    return qobject_cast<QComboBox *>(table->cellWidget(row, 3));
    return nullptr;
}

} // namespace

class TestScheduleImportDialog : public QObject
{
    Q_OBJECT

private slots:
    void previewFixMappingApplyUndo()
    {
        doc::EditorDocument document(bareHome());
        const doc::HomeDocument before = document.document();
        ui::ScheduleImportDialog dialog(&document, {kData + "google.ics", kData + "unmatched.ics"});
        coverMarch(dialog);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        // The swimming pool matches no region: listed, and Import is refused.
        QVERIFY(!dialog.preview().ok());
        QVERIFY(!importButton(dialog)->isEnabled());
        QComboBox *pool = placeCombo(dialog, QStringLiteral("Swimming pool"));
        QVERIFY(pool);
        QCOMPARE(document.undoStack()->count(), 0);

        // Choose the garden in the table, as a user would.
        pool->setCurrentIndex(pool->findData(QStringLiteral("garden")));
        emit pool->activated(pool->currentIndex());
        QTRY_VERIFY(dialog.preview().ok());
        QVERIFY(importButton(dialog)->isEnabled());
        QCOMPARE(dialog.mapping().regions.value(QStringLiteral("Swimming pool")), QStringLiteral("garden"));
        QVERIFY(placeCombo(dialog, QStringLiteral("Swimming pool"))); // still shown, now mapped
        QVERIFY(!doc::documentDifference(document.document(), before)); // nothing applied yet

        QTest::mouseClick(importButton(dialog), Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QCOMPARE(document.undoStack()->count(), 1);
        const Resident &peggy = *document.home().findResident("r01");
        QVERIFY(std::any_of(peggy.schedule.begin(), peggy.schedule.end(),
                            [](const ScheduleItem &i) { return i.title == "Swimming – Peggy Dubois" && i.region == "garden"; }));
        QCOMPARE(calendar::mappingOf(document.document()).regions.value(QStringLiteral("Swimming pool")),
                 QStringLiteral("garden"));

        document.undoStack()->undo();
        QCOMPARE(doc::documentDifference(document.document(), before), std::nullopt);
        document.undoStack()->redo();
        QVERIFY(doc::documentDifference(document.document(), before));
    }

    void mappingAPersonInPlace()
    {
        doc::EditorDocument document(bareHome());
        ui::ScheduleImportDialog dialog(&document, {kData + "unmatched.ics"});
        coverMarch(dialog);
        QCOMPARE(dialog.preview().unmatchedPeople.size(), size_t(1));
        dialog.mapPlace(QStringLiteral("Swimming pool"), QStringLiteral("garden"));
        dialog.mapPerson(QStringLiteral("Staff meeting"), QStringLiteral("r05"));
        QVERIFY(dialog.preview().unmatchedPeople.empty());
        QCOMPARE(dialog.preview().count(calendar::ItemChange::Kind::Added), 2);
        dialog.mapPerson(QStringLiteral("Staff meeting"), QString());
        QCOMPARE(dialog.preview().count(calendar::ItemChange::Kind::Added), 1);
    }

    void aBrokenFileIsListedAndNothingCanBeApplied()
    {
        doc::EditorDocument document(bareHome());
        ui::ScheduleImportDialog dialog(&document, {kData + "not-icalendar.ics", kData + "missing.ics"});
        coverMarch(dialog);
        QVERIFY(!importButton(dialog)->isEnabled());
        QTreeWidget *problems = nullptr;
        for (QTreeWidget *tree : dialog.findChildren<QTreeWidget *>())
            if (tree->headerItem()->text(4) == u"Problem")
                problems = tree;
        QVERIFY(problems);
        QCOMPARE(problems->topLevelItemCount(), 2);
        dialog.accept(); // refused
        QCOMPARE(document.undoStack()->count(), 0);
    }

    void screenshot()
    {
        doc::EditorDocument document(bareHome());
        ui::ScheduleImportDialog dialog(&document, {kData + "google.ics", kData + "outlook.ics", kData + "unmatched.ics"});
        coverMarch(dialog);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(QStringLiteral(MUSB_BINARY_DIR "/scheduleimportdialog.png")));
    }
};

QTEST_MAIN(TestScheduleImportDialog)
#include "tst_scheduleimportdialog.moc"
