// `musb schedule import|export|template` (issue 16), driving the real binary: the default home's
// schedules exported and imported again plan identically; a second import changes nothing; a
// failing import writes nothing; the database path.

#include "musbprocess.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QTest>

using musbtest::Run;
using musbtest::runMusb;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/calendar/");

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The default home in Berlin's time, with its schedules or without.
QJsonObject homeJson(bool withSchedules)
{
    QJsonObject home = musbtest::defaultHomeJson();
    QJsonObject musb = home.value(QStringLiteral("musb")).toObject();
    QJsonObject parameters = musb.value(QStringLiteral("parameters")).toObject();
    parameters.insert(QStringLiteral("time_zone"), QStringLiteral("Europe/Berlin"));
    musb.insert(QStringLiteral("parameters"), parameters);
    home.insert(QStringLiteral("musb"), musb);
    if (!withSchedules) {
        QJsonArray residents = home.value(QStringLiteral("residents")).toArray();
        for (qsizetype i = 0; i < residents.size(); ++i) {
            QJsonObject r = residents[i].toObject();
            r.insert(QStringLiteral("schedule"), QJsonArray());
            residents[i] = r;
        }
        home.insert(QStringLiteral("residents"), residents);
    }
    return home;
}

/// `musb plan --json` without its timing.
QJsonObject plan(const QString &home)
{
    const Run run = runMusb({QStringLiteral("plan"), home, QStringLiteral("--find"), QStringLiteral("r03,r07,r12,r01,r20"),
                             QStringLiteral("--at"), QStringLiteral("13:30"), QStringLiteral("--deadline"), QStringLiteral("+60"),
                             QStringLiteral("--date"), QStringLiteral("2026-03-04"), QStringLiteral("--json")});
    if (run.exitCode != 0)
        qWarning() << run.err;
    QJsonObject json = run.json();
    json.remove(QStringLiteral("timing_ms"));
    return json;
}

const QString kDate = QStringLiteral("2026-03-02");

} // namespace

class TestScheduleCommand : public QObject
{
    Q_OBJECT

private slots:
    void exportedAndReimportedPlansIdentically_data()
    {
        QTest::addColumn<QString>("format");
        QTest::newRow("ics") << "ics";
        QTest::newRow("csv") << "csv";
    }

    void exportedAndReimportedPlansIdentically()
    {
        QFETCH(QString, format);
        QTemporaryDir dir;
        const QString home = musbtest::writeHome(dir, QStringLiteral("home.json"), homeJson(true));
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const QString exported = dir.filePath(QStringLiteral("schedules.") + format);
        const Run out = runMusb({QStringLiteral("schedule"), QStringLiteral("export"), home, QStringLiteral("--") + format, exported,
                                 QStringLiteral("--date"), kDate});
        QVERIFY2(out.exitCode == 0, out.err.constData());
        const QString back = dir.filePath(QStringLiteral("back.json"));
        const Run in = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, exported, QStringLiteral("--output"),
                                back, QStringLiteral("--date"), kDate, QStringLiteral("--json")});
        QVERIFY2(in.exitCode == 0, in.err.constData());
        QCOMPARE(in.json().value(QStringLiteral("added")).toArray().size(), 178);
        QVERIFY(in.json().value(QStringLiteral("applied")).toBool());
        const QJsonObject original = plan(home);
        QVERIFY(original.contains(QStringLiteral("actions")));
        QCOMPARE(plan(back), original);
    }

    void importingTwiceChangesNothingTheSecondTime()
    {
        QTemporaryDir dir;
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const QStringList args{QStringLiteral("schedule"), QStringLiteral("import"), bare, kData + QStringLiteral("google.ics"),
                               kData + QStringLiteral("outlook.ics"), QStringLiteral("--mapping"),
                               kData + QStringLiteral("mapping.json"), QStringLiteral("--date"), kDate, QStringLiteral("--json")};
        const Run first = runMusb(args);
        QVERIFY2(first.exitCode == 0, first.err.constData());
        QVERIFY(first.json().value(QStringLiteral("added")).toArray().size() > 40);
        const QByteArray after = fileBytes(bare);
        QVERIFY(after.contains("\"source\""));
        QVERIFY(after.contains("\"calendar\"")); // the mapping is kept with the home
        // The second time without --mapping: the home's own mapping is used.
        const QStringList again = args.mid(0, 5) + args.mid(7);
        const Run second = runMusb(again);
        QVERIFY2(second.exitCode == 0, second.err.constData());
        for (const char *kind : {"added", "changed", "removed"})
            QCOMPARE(second.json().value(QLatin1String(kind)).toArray().size(), 0);
        QCOMPARE(fileBytes(bare), after);
    }

    void aFailingImportChangesNothing_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::newRow("overlap") << "overlap.ics" << "overlap-2@test";
        QTest::newRow("not iCalendar") << "not-icalendar.ics" << "not an iCalendar file";
        QTest::newRow("unknown time zone") << "unknown-timezone.ics" << "Mars/Olympus_Mons";
        QTest::newRow("unmatched place") << "unmatched.ics" << "Swimming pool";
        QTest::newRow("hourly") << "hourly.ics" << "cannot hold";
        QTest::newRow("broken csv") << "broken.csv" << "line 2";
    }

    void aFailingImportChangesNothing()
    {
        QFETCH(QString, file);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const QByteArray before = fileBytes(bare);
        const Run run = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, kData + QStringLiteral("google.ics"),
                                 kData + file, QStringLiteral("--date"), kDate});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
        QVERIFY(run.err.contains("nothing was imported"));
        QCOMPARE(fileBytes(bare), before);
        const Run toOther = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, kData + file,
                                     QStringLiteral("--output"), dir.filePath(QStringLiteral("new.json")),
                                     QStringLiteral("--date"), kDate});
        QCOMPARE(toOther.exitCode, 1);
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("new.json"))));
    }

    void dryRunWritesNothing()
    {
        QTemporaryDir dir;
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const QByteArray before = fileBytes(bare);
        const Run run = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare,
                                 kData + QStringLiteral("schedule.csv"), QStringLiteral("--mapping"),
                                 kData + QStringLiteral("mapping.json"), QStringLiteral("--dry-run"),
                                 QStringLiteral("--date"), kDate});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QVERIFY(run.out.contains("+ r02 (Rudolf Brown): Physiotherapy, mon, thu, 15:45–16:15 in Nurse station, not to be disturbed"));
        QVERIFY(run.out.contains("dry run"));
        QCOMPARE(fileBytes(bare), before);
    }

    void intoTheDatabase()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("home.sqlite"));
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        QCOMPARE(runMusb({QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), db}).exitCode, 0);
        QCOMPARE(runMusb({QStringLiteral("db"), QStringLiteral("import"), QStringLiteral("--db"), db, bare}).exitCode, 0);
        const QString name = homeJson(false).value(QStringLiteral("musb")).toObject().value(QStringLiteral("name")).toString();
        const QStringList args{QStringLiteral("schedule"), QStringLiteral("import"), QStringLiteral("--db"), db,
                               QStringLiteral("--home"), name, kData + QStringLiteral("google.ics"),
                               QStringLiteral("--date"), kDate, QStringLiteral("--json")};
        const Run first = runMusb(args);
        QVERIFY2(first.exitCode == 0, first.err.constData());
        const Run second = runMusb(args); // the sources round-trip through the database
        QVERIFY2(second.exitCode == 0, second.err.constData());
        QCOMPARE(second.json().value(QStringLiteral("added")).toArray().size(), 0);
        QCOMPARE(second.json().value(QStringLiteral("unchanged")).toInt(),
                 first.json().value(QStringLiteral("added")).toArray().size());
        const Run csv = runMusb({QStringLiteral("schedule"), QStringLiteral("export"), QStringLiteral("--db"), db,
                                 QStringLiteral("--home"), name, QStringLiteral("--resident"), QStringLiteral("r01"),
                                 QStringLiteral("--csv"), QStringLiteral("-")});
        QVERIFY2(csv.exitCode == 0, csv.err.constData());
        QVERIFY(csv.out.contains("r01,Gymnastics,games,10:00,10:45,,2026-03-02,,yes,6k3b8m1q2n4o5p6r7s8t9u0v1w@google.com"));
    }

    void usageAndInputFaults()
    {
        QTemporaryDir dir;
        const QString home = musbtest::writeHome(dir, QStringLiteral("home.json"), homeJson(true));
        QCOMPARE(runMusb({QStringLiteral("schedule"), QStringLiteral("export"), home}).exitCode, 2);
        QCOMPARE(runMusb({QStringLiteral("schedule"), QStringLiteral("import"), home}).exitCode, 2);
        QCOMPARE(runMusb({QStringLiteral("schedule"), QStringLiteral("frobnicate")}).exitCode, 2);
        const Run unknown = runMusb({QStringLiteral("schedule"), QStringLiteral("export"), home, QStringLiteral("--resident"),
                                     QStringLiteral("r99"), QStringLiteral("--csv"), QStringLiteral("-")});
        QCOMPARE(unknown.exitCode, 1);
        QVERIFY(unknown.err.contains("r99"));
        const Run zone = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), home, kData + QStringLiteral("google.ics"),
                                  QStringLiteral("--time-zone"), QStringLiteral("Mars/Base")});
        QCOMPARE(zone.exitCode, 1);
        QVERIFY(zone.err.contains("Mars/Base"));
        const Run missing = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), home, dir.filePath(QStringLiteral("nope.ics"))});
        QCOMPARE(missing.exitCode, 1);
    }

    void templateReadsBack()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("template.csv"));
        QCOMPARE(runMusb({QStringLiteral("schedule"), QStringLiteral("template"), file}).exitCode, 0);
        QVERIFY(fileBytes(file).startsWith("resident,title,room,start,end,weekdays,date,until,available,uid\n"));
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const Run run = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, file, QStringLiteral("--date"),
                                 QStringLiteral("2026-03-01"), QStringLiteral("--json")});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(run.json().value(QStringLiteral("added")).toArray().size(), 3);
    }
};

QTEST_GUILESS_MAIN(TestScheduleCommand)
#include "tst_schedulecommand.moc"
