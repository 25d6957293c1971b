// Reading iCalendar files as Google Calendar, Outlook and Nextcloud write them (issue 16): time
// zones with daylight saving, weekly rules with exceptions, all-day events, cancellations.

#include "calendar/icalendarreader.h"

#include <QFile>
#include <QTest>

using namespace musb;
using namespace musb::calendar;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/calendar/");
const ImportWindow kWindow{Date{2026, 3, 2}, 35}; // Mon 2 March … Sun 5 April 2026: both DST changes

QByteArray sample(const QString &name)
{
    QFile f(kData + name);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

ReadResult read(const QString &name, const QString &zone = QStringLiteral("Europe/Berlin"))
{
    return readICalendar(sample(name), name, zone, kWindow);
}

std::vector<CalendarEntry> withUid(const ReadResult &r, const QString &uidStart)
{
    std::vector<CalendarEntry> out;
    for (const CalendarEntry &e : r.entries)
        if (e.uid.startsWith(uidStart))
            out.push_back(e);
    return out;
}

/// "YYYY-MM-DD HH:MM" of each dated entry.
QStringList occurrences(const std::vector<CalendarEntry> &entries)
{
    QStringList out;
    for (const CalendarEntry &e : entries)
        out << QString::fromStdString(e.date ? e.date->toString() : std::string("rule")) + u' '
                   + QString::fromStdString(formatTimeOfDay(e.start)).left(5);
    out.sort();
    return out;
}

int errors(const ReadResult &r)
{
    return int(std::count_if(r.problems.begin(), r.problems.end(), [](const Problem &p) { return p.isError(); }));
}

} // namespace

class TestICalendarReader : public QObject
{
    Q_OBJECT

private slots:
    void googleWeeklyRuleWithExceptions()
    {
        const ReadResult r = read(QStringLiteral("google.ics"));
        QCOMPARE(errors(r), 0);
        // Mon and Thu at 10:00 across the DST change of 29 March; 12 March excluded, 16 March
        // cancelled, 19 March moved to 11:00.
        QCOMPARE(occurrences(withUid(r, QStringLiteral("6k3b"))),
                 (QStringList{"2026-03-02 10:00", "2026-03-05 10:00", "2026-03-09 10:00", "2026-03-19 11:00",
                              "2026-03-23 10:00", "2026-03-26 10:00", "2026-03-30 10:00", "2026-04-02 10:00"}));
        const auto gym = withUid(r, QStringLiteral("6k3b"));
        QCOMPARE(gym.front().end - gym.front().start, 45.0 * 60);
        QCOMPARE(gym.front().emails, (QStringList{"peggy.dubois@example.org", "rudolf.brown@example.org"}));
        QCOMPARE(gym.front().names, (QStringList{"Peggy Dubois", "Rudolf Brown"}));
        QCOMPARE(gym.front().location, QStringLiteral("Games room"));
    }

    void googleUnboundedRuleBecomesWeekdays()
    {
        const auto bingo = withUid(read(QStringLiteral("google.ics")), QStringLiteral("0bingo"));
        QCOMPARE(bingo.size(), size_t(1));
        QVERIFY(!bingo[0].date);
        QCOMPARE(bingo[0].days, std::vector<Weekday>{Weekday::Wed});
        QCOMPARE(bingo[0].start, 16.0 * 3600);
        QCOMPARE(bingo[0].end, 17.0 * 3600);
        QCOMPARE(bingo[0].categories, QStringList{"Everyone"});
    }

    void allDayEventIsAnAbsence()
    {
        const auto stay = withUid(read(QStringLiteral("google.ics")), QStringLiteral("0hospital"));
        QCOMPARE(stay.size(), size_t(1));
        QCOMPARE(stay[0].kind, CalendarEntry::Kind::Absence);
        QCOMPARE(stay[0].from, (Date{2026, 3, 10}));
        QCOMPARE(stay[0].to, (Date{2026, 3, 12})); // DTEND is exclusive
    }

    void utcTimesInTheHomesZone()
    {
        const auto dentist = withUid(read(QStringLiteral("google.ics")), QStringLiteral("0dentist"));
        QCOMPARE(occurrences(dentist), QStringList{"2026-03-04 10:30"}); // 09:30Z in CET
        const auto inLondon = withUid(read(QStringLiteral("google.ics"), QStringLiteral("Europe/London")),
                                      QStringLiteral("0dentist"));
        QCOMPARE(occurrences(inLondon), QStringList{"2026-03-04 09:30"});
    }

    void cancelledEventIsListed()
    {
        const ReadResult r = read(QStringLiteral("google.ics"));
        QCOMPARE(r.cancelled, QStringList{"0choir00000000000000004@google.com"});
        QVERIFY(withUid(r, QStringLiteral("0choir")).empty());
    }

    void outlookWindowsZoneUntilAndExdate()
    {
        const ReadResult r = read(QStringLiteral("outlook.ics"));
        QCOMPARE(errors(r), 0);
        // UNTIL 13:00Z on 31 March is 15:00 CEST: included; 17 March excluded.
        QCOMPARE(occurrences(withUid(r, QStringLiteral("040000008200E00074C5B7101A82E00800000000F0"))),
                 (QStringList{"2026-03-03 15:00", "2026-03-10 15:00", "2026-03-24 15:00", "2026-03-31 15:00"}));
        const auto visit = withUid(r, QStringLiteral("040000008200E00074C5B7101A82E00800000000AB"));
        QCOMPARE(visit.size(), size_t(1));
        QCOMPARE(visit[0].kind, CalendarEntry::Kind::Absence);
        QCOMPARE(visit[0].to, (Date{2026, 3, 21}));
        QCOMPARE(visit[0].summary, QStringLiteral("Ursula Rossi with her daughter"));
    }

    void otherZonesDaylightSavingMovesTheTime()
    {
        // New York changes on 8 March, Berlin on 29 March: 11:00 in New York is 17:00 in Berlin,
        // but 16:00 between the two changes; so the rule is expanded, not kept as weekdays.
        const ReadResult r = read(QStringLiteral("nextcloud.ics"));
        QCOMPARE(errors(r), 0);
        QCOMPARE(occurrences(withUid(r, QStringLiteral("1f2e"))),
                 (QStringList{"2026-03-06 17:00", "2026-03-13 16:00", "2026-03-20 16:00", "2026-03-27 16:00",
                              "2026-04-03 17:00"}));
        QCOMPARE(occurrences(withUid(r, QStringLiteral("7a8b"))),
                 (QStringList{"2026-03-02 08:30", "2026-03-03 08:30", "2026-03-04 08:30", "2026-03-05 08:30",
                              "2026-03-06 08:30"})); // COUNT=5
        QCOMPARE(occurrences(withUid(r, QStringLiteral("9d8c"))), QStringList{"2026-03-05 14:00"}); // floating
    }

    void windowLimitsExpansion()
    {
        const ReadResult r = readICalendar(sample(QStringLiteral("google.ics")), QStringLiteral("google.ics"),
                                           QStringLiteral("Europe/Berlin"), ImportWindow{Date{2026, 3, 2}, 7});
        QCOMPARE(occurrences(withUid(r, QStringLiteral("6k3b"))), (QStringList{"2026-03-02 10:00", "2026-03-05 10:00"}));
        QVERIFY(withUid(r, QStringLiteral("0hospital")).empty());
        QVERIFY(r.outsideWindow >= 1);
    }

    void brokenFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("zone");
        QTest::addColumn<QString>("message");
        QTest::newRow("not iCalendar") << "not-icalendar.ics" << "Europe/Berlin" << "not an iCalendar file";
        QTest::newRow("unknown time zone") << "unknown-timezone.ics" << "Europe/Berlin" << "Mars/Olympus_Mons";
        QTest::newRow("hourly rule") << "hourly.ics" << "Europe/Berlin" << "cannot hold";
        QTest::newRow("unknown home zone") << "google.ics" << "Atlantis/Capital" << "Atlantis/Capital";
        QTest::newRow("a spreadsheet") << "schedule.csv" << "Europe/Berlin" << "not an iCalendar file";
    }

    void brokenFiles()
    {
        QFETCH(QString, file);
        QFETCH(QString, zone);
        QFETCH(QString, message);
        const ReadResult r = read(file, zone);
        QVERIFY(r.entries.empty());
        QCOMPARE(errors(r), 1);
        QVERIFY2(r.problems[0].text().contains(message), qPrintable(r.problems[0].text()));
        QVERIFY(r.problems[0].text().startsWith(file));
    }

    void problemsNameSummaryDateAndUid()
    {
        const ReadResult r = read(QStringLiteral("unknown-timezone.ics"));
        QCOMPARE(r.problems.size(), size_t(1));
        QCOMPARE(r.problems[0].uid, QStringLiteral("tz-1@test"));
        QCOMPARE(r.problems[0].summary, QStringLiteral("Walk – Peggy Dubois"));
        QCOMPARE(r.problems[0].date, QStringLiteral("2026-03-04"));
    }

    void knownTimeZones()
    {
        QVERIFY(isKnownTimeZone(QStringLiteral("Europe/Berlin")));
        QVERIFY(isKnownTimeZone(QStringLiteral("UTC")));
        QVERIFY(!isKnownTimeZone(QStringLiteral("Europe/Atlantis")));
        QVERIFY(!isKnownTimeZone(QString()));
    }
};

QTEST_GUILESS_MAIN(TestICalendarReader)
#include "tst_icalendarreader.moc"
