// The mouse wheel over a panel (issue 29, item 6): it scrolled the Simulation panel's seed as it
// passed over it. A spin box or a combo box takes the wheel only when it has the focus; otherwise
// the panel under it scrolls, in every dock of the studio.

#include "../studiotestsupport.h"

#include "homesession.h"
#include "mainwindow.h"
#include "tools/abstracttool.h"

#include <QComboBox>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>
#include <QWheelEvent>

using namespace musb;
using namespace musb::ui;

namespace {

/// One notch of the wheel, down, over the middle of w.
void wheelDown(QWidget *w)
{
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent event(at, w->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &event);
}

} // namespace

class TestWheel : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aSpinBoxPassedOverKeepsItsValueAndThePanelScrolls()
    {
        auto w = test::shownWindow(QSize(1366, 768));
        QVERIFY(w->session()->openFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")));
        auto *dock = w->findChild<QDockWidget *>(QStringLiteral("simulationDock"));
        QVERIFY(dock);
        dock->raise();
        QTest::qWait(30);
        auto *area = qobject_cast<QScrollArea *>(dock->widget());
        auto *seed = dock->findChild<QSpinBox *>(QStringLiteral("SimulationSeed"));
        QVERIFY(area && seed && seed->isVisible());
        QVERIFY2(area->verticalScrollBar()->maximum() > 0, "the panel has nothing to scroll at this size");
        const int value = seed->value();
        const int scrolled = area->verticalScrollBar()->value();
        wheelDown(seed);
        QCOMPARE(seed->value(), value);
        QVERIFY2(area->verticalScrollBar()->value() > scrolled, "the panel did not scroll");
        QCOMPARE(seed->focusPolicy(), Qt::StrongFocus); // a wheel gives it no focus either

        // A combo box in another dock alike.
        auto *from = w->findChild<QComboBox *>(QStringLiteral("SearchFrom"));
        QVERIFY(from && from->count() > 2);
        w->findChild<QDockWidget *>(QStringLiteral("SearchDock"))->raise();
        QTest::qWait(30);
        const int index = from->currentIndex();
        wheelDown(from);
        QCOMPARE(from->currentIndex(), index);

        // Once the user is in the field, the wheel is its own.
        w->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w.get()));
        dock->raise();
        QTest::qWait(30);
        seed->setFocus();
        QTRY_VERIFY(seed->hasFocus());
        wheelDown(seed);
        QCOMPARE(seed->value(), value - 1);
    }
};

QTEST_MAIN(TestWheel)
#include "tst_wheel.moc"
