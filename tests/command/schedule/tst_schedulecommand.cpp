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

    void aZonedCalendarNeedsTheHomesZone()
    {
        // A Berlin calendar into a home that names no zone, on a UTC machine: refused, naming the
        // zone and --time-zone, the home unchanged; with --time-zone it is imported and kept.
        QTemporaryDir dir;
        QJsonObject json = homeJson(false);
        QJsonObject musb = json.value(QStringLiteral("musb")).toObject();
        QJsonObject parameters = musb.value(QStringLiteral("parameters")).toObject();
        parameters.remove(QStringLiteral("time_zone"));
        musb.insert(QStringLiteral("parameters"), parameters);
        json.insert(QStringLiteral("musb"), musb);
        const QString bare = musbtest::writeHome(dir, QStringLiteral("zoneless.json"), json);
        const QByteArray before = fileBytes(bare);
        const QByteArray tz = qgetenv("TZ");
        qputenv("TZ", "UTC");
        const QStringList args{QStringLiteral("schedule"), QStringLiteral("import"), bare, kData + QStringLiteral("google.ics"),
                               QStringLiteral("--mapping"), kData + QStringLiteral("mapping.json"), QStringLiteral("--date"), kDate};
        const Run refused = runMusb(args);
        const QByteArray afterRefusal = fileBytes(bare);
        const Run zoned = runMusb(args + QStringList{QStringLiteral("--time-zone"), QStringLiteral("Europe/Berlin")});
        tz.isNull() ? qunsetenv("TZ") : qputenv("TZ", tz);
        QCOMPARE(refused.exitCode, 1);
        QVERIFY2(refused.err.contains("Europe/Berlin") && refused.err.contains("--time-zone"), refused.err.constData());
        QCOMPARE(afterRefusal, before);
        QVERIFY2(zoned.exitCode == 0, zoned.err.constData());
        QVERIFY(fileBytes(bare).contains("\"time_zone\": \"Europe/Berlin\""));
    }

    void manyOverlapsAreOneLine()
    {
        // Eight items of one resident on top of each other: three listed, one line for the rest.
        QTemporaryDir dir;
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        QByteArray csv = "resident,title,room,start,end,weekdays,date,until,available,uid\n";
        for (int i = 0; i < 8; ++i)
            csv += "r01,Visit " + QByteArray::number(i) + ",visit,10:00,11:00,mon,,,yes,\n";
        const QString file = musbtest::writeFile(dir, QStringLiteral("stacked.csv"), csv);
        const Run run = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, file, QStringLiteral("--date"), kDate});
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(run.err.count("overlaps"), 3);
        QVERIFY2(run.err.contains("4 more items of r01 overlap others"), run.err.constData());
    }

    void anExportReadBackChangesNothing()
    {
        // Only the items' source file differs: nothing in the schedule changed, and the
        // report says so (it said "85 changed").
        QTemporaryDir dir;
        const QString bare = musbtest::writeHome(dir, QStringLiteral("bare.json"), homeJson(false));
        const Run first = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, kData + QStringLiteral("google.ics"),
                                   QStringLiteral("--mapping"), kData + QStringLiteral("mapping.json"),
                                   QStringLiteral("--date"), kDate, QStringLiteral("--json")});
        QVERIFY2(first.exitCode == 0, first.err.constData());
        const int imported = int(first.json().value(QStringLiteral("added")).toArray().size());
        QVERIFY(imported > 10);
        const QString csv = dir.filePath(QStringLiteral("exported.csv"));
        QCOMPARE(runMusb({QStringLiteral("schedule"), QStringLiteral("export"), bare, QStringLiteral("--csv"), csv}).exitCode, 0);
        const Run back = runMusb({QStringLiteral("schedule"), QStringLiteral("import"), bare, csv, QStringLiteral("--date"),
                                  kDate, QStringLiteral("--json")});
        QVERIFY2(back.exitCode == 0, back.err.constData());
        for (const char *kind : {"added", "changed", "removed"})
            QVERIFY2(back.json().value(QLatin1String(kind)).toArray().isEmpty(), kind);
        QCOMPARE(back.json().value(QStringLiteral("unchanged")).toInt(), imported);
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
