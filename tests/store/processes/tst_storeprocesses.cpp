// The store across processes (SPEC §8): a process killed in the middle of an import leaves the
// database as it was; two processes writing at once lose nothing; a day is learned once.

#include "storetestsupport.h"

#include "planning/learnedbehaviour.h"
#include "store/store.h"
#include "store/storeerror.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace musb;
using namespace musb::store;

namespace {

const QString kHelper = QStringLiteral(STORE_HELPER);

QString finish(QProcess &p, int timeoutMs = 300000)
{
    if (!p.waitForFinished(timeoutMs))
        return QStringLiteral("timed out");
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QStringLiteral("exit %1: %2").arg(p.exitCode()).arg(QString::fromUtf8(p.readAllStandardError()));
    return {};
}

} // namespace

class TestStoreProcesses : public storetest::StoreTest
{
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void aKilledImportLeavesTheDatabaseAsItWas_data()
    {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<bool>("replace");
        for (const QString &backend : storetest::backends()) {
            QTest::addRow("%s: new home", qPrintable(backend)) << backend << false;
            QTest::addRow("%s: replacing a home", qPrintable(backend)) << backend << true;
        }
    }
    void aKilledImportLeavesTheDatabaseAsItWas()
    {
        QFETCH(bool, replace);
        STORETEST_DATABASE(db);
        const doc::HomeDocument small = storetest::corridorHome("Big", 4);
        {
            Store store(db, OpenOptions{true, {}, true});
            store.importHome(storetest::corridorHome("Maple", 3));
            if (replace)
                store.importHome(small);
        }
        // 3,000 rooms: some 19,000 rows, killed when half of them are written.
        QProcess helper;
        helper.start(kHelper, {QStringLiteral("import"), db, QStringLiteral("Big"), QStringLiteral("3000"),
                               replace ? QStringLiteral("replace") : QStringLiteral("new"), QStringLiteral("0.5")});
        QVERIFY(helper.waitForStarted());
        QByteArray out;
        while (!out.contains("PAUSED") && helper.state() == QProcess::Running) {
            helper.waitForReadyRead(1000);
            out += helper.readAllStandardOutput();
        }
        QVERIFY2(out.contains("PAUSED"), helper.readAllStandardError().constData());
        helper.kill(); // SIGKILL: no destructor, no rollback from the process itself
        QVERIFY(helper.waitForFinished(10000));
        QCOMPARE(helper.exitStatus(), QProcess::CrashExit);

        Store store(db); // the next open succeeds
        const std::vector<HomeSummary> homes = store.homes();
        QCOMPARE(homes.size(), size_t(replace ? 2 : 1));
        if (replace) {
            const StoredHome big = store.loadHome(QStringLiteral("Big"));
            QCOMPARE(big.version, qint64(1));
            QCOMPARE(storetest::difference(small, big.document), QString());
        } else {
            QVERIFY(!store.hasHome(QStringLiteral("Big")));
        }
        QCOMPARE(store.loadHome(QStringLiteral("Maple")).document.home.residents.size(), size_t(3));
        // …and takes writes again.
        ImportOptions again;
        again.replace = true;
        store.importHome(storetest::corridorHome("Big", 5), again);
        QCOMPARE(store.loadHome(QStringLiteral("Big")).document.home.residents.size(), size_t(5));
    }

    void twoWritersLoseNoDetections_data() { storetest::addBackendRows(); }
    void twoWritersLoseNoDetections()
    {
        STORETEST_DATABASE(db);
        {
            Store store(db, OpenOptions{true, {}, true});
            store.setRetentionDays(36500); // the detections are of 2024: keep them
            store.importHome(storetest::corridorHome("Maple", 2));
        }
        const int count = 250;
        QProcess first, second;
        for (auto [process, resident] : {std::pair{&first, "r1"}, {&second, "r2"}})
            process->start(kHelper, {QStringLiteral("detect"), db, QStringLiteral("Maple"), QString::fromLatin1(resident),
                                     QString::number(count)});
        QCOMPARE(finish(first), QString());
        QCOMPARE(finish(second), QString());

        Store store(db);
        const std::vector<Detection> seen = store.detections(QStringLiteral("Maple"), Date{2024, 3, 4});
        QCOMPARE(seen.size(), size_t(2 * count));
        QSet<QString> distinct;
        for (const Detection &d : seen)
            distinct << QStringLiteral("%1@%2").arg(QString::fromStdString(d.resident)).arg(d.time);
        QCOMPARE(distinct.size(), 2 * count);
    }

    void twoLearnersLearnADayOnce_data() { storetest::addBackendRows(); }
    void twoLearnersLearnADayOnce()
    {
        STORETEST_DATABASE(db);
        {
            Store store(db, OpenOptions{true, {}, true});
            store.setRetentionDays(36500);
            doc::HomeDocument home = storetest::corridorHome("Maple", 2);
            home.home.params.alpha = 0.1;
            store.importHome(home);
            store.addDetections(QStringLiteral("Maple"), Date{2024, 3, 4}, {{"r1", "lounge", 36000}});
        }
        QProcess first, second;
        for (QProcess *p : {&first, &second})
            p->start(kHelper, {QStringLiteral("learn"), db, QStringLiteral("Maple"), QStringLiteral("2024-03-04")});
        QCOMPARE(finish(first), QString());
        QCOMPARE(finish(second), QString());
        const QString outcomes = QString::fromUtf8(first.readAllStandardOutput() + second.readAllStandardOutput());
        QCOMPARE(outcomes.count(u"learned"), 1);
        QCOMPARE(outcomes.count(u"already"), 1);

        Store store(db);
        const Home home = store.loadHome(QStringLiteral("Maple")).document.home;
        // Once: 0.1·1 + 0.9·1/4 in the lounge (twice would give 0.1 + 0.9·0.325 = 0.3925).
        const double lounge = store.learnedBehaviour(QStringLiteral("Maple"), home).distribution("r1", 36000)[1];
        QVERIFY2(std::abs(lounge - 0.325) < 1e-12, qPrintable(QString::number(lounge, 'g', 17)));
    }
};

STORETEST_MAIN(TestStoreProcesses)
#include "tst_storeprocesses.moc"
