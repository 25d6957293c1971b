// Importing calendars into a home (issue 16): mapping, re-import that updates instead of
// duplicating, conflicts and unmatched names listed, CSV, and export that reads back.

#include "calendar/calendarmapping.h"
#include "calendar/csvschedule.h"
#include "calendar/icalendarwriter.h"
#include "calendar/itemsource.h"
#include "calendar/scheduleimport.h"
#include "document/homefile.h"

#include <QFile>
#include <QTest>

using namespace musb;
using namespace musb::calendar;

namespace {

const QString kData = QStringLiteral(MUSB_TEST_DATA "/calendar/");
const ImportWindow kWindow{Date{2026, 3, 2}, 35};

QByteArray sample(const QString &name)
{
    QFile f(kData + name);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

ImportSource source(const QString &name)
{
    return {kData + name, sample(name)};
}

/// The default home (25 residents, 40 regions) in Berlin's time, with or without its schedules.
doc::HomeDocument defaultHome(bool withSchedules)
{
    doc::LoadResult loaded = doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json"));
    doc::HomeDocument d = *loaded.document;
    setTimeZone(d, QStringLiteral("Europe/Berlin"));
    if (!withSchedules) {
        for (Resident &p : d.home.residents) {
            p.schedule.clear();
            p.absent.clear();
        }
        d.extraScheduleItem.clear();
        d.extraAbsence.clear();
    }
    return d;
}

CalendarMapping testMapping()
{
    QStringList errors;
    const CalendarMapping m = readMappingFile(kData + QStringLiteral("mapping.json"), &errors);
    if (!errors.isEmpty())
        qWarning() << errors;
    return m;
}

ImportPreview import(const doc::HomeDocument &home, const std::vector<ImportSource> &sources,
                     std::optional<CalendarMapping> mapping = testMapping())
{
    return previewImport(home, sources, ImportOptions{std::move(mapping), kWindow});
}

const Resident &resident(const doc::HomeDocument &d, const char *id)
{
    return *d.home.findResident(id);
}

std::vector<ScheduleItem> titled(const Resident &p, const std::string &title)
{
    std::vector<ScheduleItem> out;
    for (const ScheduleItem &i : p.schedule)
        if (i.title == title)
            out.push_back(i);
    return out;
}

/// Every resident's items and absences as sorted lines: schedules compare regardless of order.
QStringList scheduleLines(const doc::HomeDocument &d)
{
    QStringList lines;
    for (const Resident &p : d.home.residents) {
        for (const ScheduleItem &i : p.schedule) {
            QStringList days;
            for (const Weekday w : i.days)
                days << QString::fromUtf8(weekdayName(w).data());
            lines << QStringLiteral("%1 %2-%3 %4 %5 %6 %7 %8")
                         .arg(QString::fromStdString(p.id))
                         .arg(i.start)
                         .arg(i.end)
                         .arg(QString::fromStdString(i.region), i.available ? "yes" : "no",
                              QString::fromStdString(i.title), days.join(u','),
                              i.date ? QString::fromStdString(i.date->toString()) : QString());
        }
        for (const Absence &a : p.absent)
            lines << QStringLiteral("%1 absent %2 %3 %4")
                         .arg(QString::fromStdString(p.id), QString::fromStdString(a.from.toString()),
                              QString::fromStdString(a.to.toString()), QString::fromStdString(a.reason));
    }
    lines.sort();
    return lines;
}

QStringList errorTexts(const ImportPreview &p)
{
    QStringList out;
    for (const Problem &problem : p.problems)
        if (problem.isError())
            out << problem.text();
    return out;
}

/// home, written as iCalendar and as CSV, reads back into the bare default home from each file
/// without a mapping (the ids in the files are enough) as the same schedule.
void readsBack(const doc::HomeDocument &home)
{
    for (const ImportSource &file : {ImportSource{QStringLiteral("export.ics"), writeICalendar(home, {{}, kWindow.from})},
                                     ImportSource{QStringLiteral("export.csv"), writeCsv(home)}}) {
        const ImportPreview back = import(defaultHome(false), {file}, CalendarMapping{});
        QVERIFY2(back.ok(), qPrintable(file.name + u'\n' + errorTexts(back).join(u'\n')));
        QCOMPARE(scheduleLines(back.result), scheduleLines(home));
    }
}

const std::vector<ImportSource> &threeCalendars()
{
    static const std::vector<ImportSource> sources{source(QStringLiteral("google.ics")),
                                                   source(QStringLiteral("outlook.ics")),
                                                   source(QStringLiteral("nextcloud.ics"))};
    return sources;
}

} // namespace

class TestScheduleImport : public QObject
{
    Q_OBJECT

private slots:
    void googleCalendarMapsPeoplePlacesAndAvailability()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("google.ics"))});
        QVERIFY2(p.ok(), qPrintable(errorTexts(p).join(u'\n')));
        const doc::HomeDocument &d = p.result;
        // Attendees by name: the gymnastics for Peggy and Rudolf, a group event (available).
        QCOMPARE(titled(resident(d, "r01"), "Gymnastics").size(), size_t(7));
        QCOMPARE(titled(resident(d, "r02"), "Gymnastics (later today)").size(), size_t(1));
        QCOMPARE(titled(resident(d, "r01"), "Gymnastics")[0].region, std::string("games"));
        QVERIFY(titled(resident(d, "r01"), "Gymnastics")[0].available);
        // "Everyone": the Bingo for all 25, kept as a weekly item.
        for (const Resident &r : d.home.residents) {
            const auto bingo = titled(r, "Bingo");
            QCOMPARE(bingo.size(), size_t(1));
            QCOMPARE(bingo[0].days, std::vector<Weekday>{Weekday::Wed});
            QCOMPARE(bingo[0].region, std::string("dining"));
        }
        // A name in the summary, no location: the resident's own room, not to be disturbed.
        const auto dentist = titled(resident(d, "r03"), "Dentist: Walter Baker");
        QCOMPARE(dentist.size(), size_t(1));
        QCOMPARE(dentist[0].region, std::string("p03"));
        QVERIFY(!dentist[0].available);
        // The all-day hospital stay: an absence.
        QCOMPARE(resident(d, "r01").absent.size(), size_t(1));
        QCOMPARE(resident(d, "r01").absent[0].to, (Date{2026, 3, 12}));
        // Each item remembers where it came from.
        const ItemSource s = sourceOf(d.extraScheduleItem.value(doc::HomeDocument::itemKey("r03", 1))); // after the Bingo, in file order
        QCOMPARE(s.file, QStringLiteral("google.ics"));
        QCOMPARE(s.uid, QStringLiteral("0dentist000000000000003@google.com"));
        QCOMPARE(p.count(ItemChange::Kind::Added), 8 + 8 + 25 + 1 + 1);
        QVERIFY(doc::checkHome(d).empty() || !hasErrors(doc::checkHome(d)));
    }

    void outlookAndNextcloudThroughTheMapping()
    {
        const ImportPreview p = import(defaultHome(false), threeCalendars());
        QVERIFY2(p.ok(), qPrintable(errorTexts(p).join(u'\n')));
        const doc::HomeDocument &d = p.result;
        QCOMPARE(titled(resident(d, "r07"), "Physiotherapy").size(), size_t(4)); // by e-mail (any case)
        QCOMPARE(titled(resident(d, "r07"), "Physiotherapy")[0].region, std::string("nurse"));
        QCOMPARE(resident(d, "r07").absent.size(), size_t(1));
        QCOMPARE(titled(resident(d, "r06"), "Video call with family").size(), size_t(5)); // category = name
        QCOMPARE(titled(resident(d, "r08"), "Eye drops (Olga Fuchs)")[0].region, std::string("p08")); // "Room 8"
        // A category naming a group in the mapping.
        QCOMPARE(titled(resident(d, "r01"), "Hairdresser").size(), size_t(1));
        QCOMPARE(titled(resident(d, "r02"), "Hairdresser").size(), size_t(1));
        QVERIFY(!hasErrors(doc::checkHome(d)));
    }

    void importingTheSameFilesTwiceChangesNothing()
    {
        const ImportPreview first = import(defaultHome(false), threeCalendars());
        QVERIFY(first.ok());
        const ImportPreview second = import(first.result, threeCalendars());
        QVERIFY(second.ok());
        QVERIFY(!second.changesAnything());
        QCOMPARE(second.unchanged, int(first.changes.size()));
        QCOMPARE(doc::documentDifference(second.result, first.result), std::nullopt);
    }

    void reimportUpdatesRemovesAndLeavesHandTypedItems()
    {
        doc::HomeDocument home = defaultHome(false);
        ScheduleItem typed;
        typed.start = 9 * 3600;
        typed.end = 9.5 * 3600;
        typed.region = "garden";
        typed.title = "Feed the birds";
        home.home.residents[4].schedule.push_back(typed);
        const ImportPreview first = import(home, {source(QStringLiteral("google.ics"))});
        QVERIFY(first.ok());

        QByteArray next = sample(QStringLiteral("google.ics"));
        next.replace("DTSTART:20260304T093000Z", "DTSTART:20260304T103000Z")
            .replace("DTEND:20260304T103000Z", "DTEND:20260304T113000Z")
            .replace("UID:0bingo0000000000000001@google.com\r\nCATEGORIES:Everyone\r\nLOCATION:Dining hall\r\n"
                     "STATUS:CONFIRMED",
                     "UID:0bingo0000000000000001@google.com\r\nCATEGORIES:Everyone\r\nLOCATION:Dining hall\r\n"
                     "STATUS:CANCELLED");
        QVERIFY(next.contains("STATUS:CANCELLED\r\nSUMMARY:Bingo"));
        const ImportPreview second = import(first.result, {{kData + QStringLiteral("google.ics"), next}});
        QVERIFY2(second.ok(), qPrintable(errorTexts(second).join(u'\n')));
        QCOMPARE(second.count(ItemChange::Kind::Removed), 25);  // the Bingo, cancelled
        QCOMPARE(second.count(ItemChange::Kind::Changed), 1);   // the dentist, an hour later
        QCOMPARE(second.count(ItemChange::Kind::Added), 0);
        QCOMPARE(titled(resident(second.result, "r03"), "Dentist: Walter Baker")[0].start, 11.5 * 3600);
        QVERIFY(titled(resident(second.result, "r10"), "Bingo").empty());
        QCOMPARE(titled(resident(second.result, "r05"), "Feed the birds").size(), size_t(1));
    }

    void anEventOverlappingAnotherItemIsAConflict()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("overlap.ics"))});
        QVERIFY(!p.ok());
        const QStringList errors = errorTexts(p);
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains(QStringLiteral("overlap-2@test")) && errors[0].contains(QStringLiteral("2026-03-04"))
                     && errors[0].contains(QStringLiteral("Hearing test")) && errors[0].contains(QStringLiteral("overlaps")),
                 qPrintable(errors[0]));
        // Against an item of the home's own schedule, too: the default home has breakfast 08–09.
        const ImportPreview q = import(defaultHome(true), {source(QStringLiteral("nextcloud.ics"))});
        QVERIFY(!q.ok());
        QVERIFY(errorTexts(q).join(u'\n').contains(QStringLiteral("Eye drops")));
    }

    void unmatchedPeopleAndPlacesAreListedAndTheMappingFixesThem()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("unmatched.ics"))});
        QVERIFY(!p.ok());
        QCOMPARE(p.unmatchedPlaces.size(), size_t(1));
        QCOMPARE(p.unmatchedPlaces[0].key, QStringLiteral("Swimming pool"));
        QCOMPARE(p.unmatchedPlaces[0].uid, QStringLiteral("pool-1@test"));
        QCOMPARE(p.unmatchedPeople.size(), size_t(1));
        QCOMPARE(p.unmatchedPeople[0].key, QStringLiteral("Staff meeting"));

        CalendarMapping fixed = testMapping();
        fixed.regions.insert(QStringLiteral("swimming pool"), QStringLiteral("garden"));
        const ImportPreview q = import(defaultHome(false), {source(QStringLiteral("unmatched.ics"))}, fixed);
        QVERIFY2(q.ok(), qPrintable(errorTexts(q).join(u'\n')));
        QCOMPARE(titled(resident(q.result, "r01"), "Swimming – Peggy Dubois")[0].region, std::string("garden"));
        QCOMPARE(mappingOf(q.result), fixed); // the mapping used is kept with the home
    }

    void aMappingThatNamesNothingIsAnError()
    {
        CalendarMapping bad;
        bad.regions.insert(QStringLiteral("Pool"), QStringLiteral("no-such-region"));
        bad.residents.insert(QStringLiteral("Zed"), {QStringLiteral("r99")});
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("google.ics"))}, bad);
        QCOMPARE(errorTexts(p).size(), 2);
    }

    void brokenFilesFailAndListEveryFault()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("not-icalendar.ics")),
                                                            source(QStringLiteral("unknown-timezone.ics")),
                                                            source(QStringLiteral("hourly.ics"))});
        QVERIFY(!p.ok());
        QCOMPARE(errorTexts(p).size(), 3);
        QVERIFY(!p.changesAnything());
    }

    void spreadsheetFromTheTemplate()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("schedule.csv"))});
        QVERIFY2(p.ok(), qPrintable(errorTexts(p).join(u'\n')));
        const doc::HomeDocument &d = p.result;
        QCOMPARE(titled(resident(d, "r01"), "Breakfast").size(), size_t(1));
        QVERIFY(titled(resident(d, "r01"), "Breakfast")[0].days.empty());
        const auto physio = titled(resident(d, "r02"), "Physiotherapy"); // by name, room by name
        QCOMPARE(physio.size(), size_t(1));
        QCOMPARE(physio[0].region, std::string("nurse"));
        QCOMPARE(physio[0].days, (std::vector<Weekday>{Weekday::Mon, Weekday::Thu}));
        QVERIFY(!physio[0].available);
        QCOMPARE(titled(resident(d, "r03"), "Podiatrist")[0].region, std::string("dining")); // mapped room
        QCOMPARE(titled(resident(d, "r03"), "Podiatrist")[0].date, (Date{2026, 3, 5}));
        QCOMPARE(resident(d, "r04").absent.size(), size_t(1));
        QCOMPARE(resident(d, "r04").absent[0].reason, std::string("Holiday with son"));
        const ImportPreview again = import(d, {source(QStringLiteral("schedule.csv"))});
        QVERIFY(!again.changesAnything());
    }

    void brokenSpreadsheets()
    {
        const ImportPreview p = import(defaultHome(false), {source(QStringLiteral("broken.csv"))});
        const QStringList errors = errorTexts(p);
        QCOMPARE(errors.size(), 4);
        QVERIFY(errors.join(u'\n').contains(QStringLiteral("line 2: start and end must be times")));
        QVERIFY(errors.join(u'\n').contains(QStringLiteral("“someday” is not a weekday")));
        QVERIFY(errors.join(u'\n').contains(QStringLiteral("“Nobody Known”, who is no resident")));
        QVERIFY(errors.join(u'\n').contains(QStringLiteral("line 5: ends at 13:00")));
        const ImportPreview q = import(defaultHome(false), {source(QStringLiteral("not-a-schedule.csv"))});
        QCOMPARE(errorTexts(q).size(), 1);
        QVERIFY(errorTexts(q)[0].contains(QStringLiteral("not a schedule spreadsheet")));
    }

    void exportThenImportGivesTheSameSchedule()
    {
        const ImportPreview imported = import(defaultHome(false), {source(QStringLiteral("google.ics")),
                                                                   source(QStringLiteral("outlook.ics")),
                                                                   source(QStringLiteral("nextcloud.ics")),
                                                                   source(QStringLiteral("schedule.csv"))});
        QVERIFY(imported.ok());
        readsBack(imported.result);
        const QByteArray ics = writeICalendar(imported.result, {{}, kWindow.from});
        // Into the home it came from: nothing new.
        const ImportPreview same = import(imported.result, {{QStringLiteral("export.ics"), ics}}, CalendarMapping{});
        QVERIFY(same.ok());
        QVERIFY(!same.changesAnything());
    }

    void absencesWithAndWithoutReasonReadBack()
    {
        doc::HomeDocument home = defaultHome(false);
        home.home.residents[0].absent.push_back({Date{2026, 3, 3}, Date{2026, 3, 3}, ""});
        home.home.residents[1].absent.push_back({Date{2026, 3, 4}, Date{2026, 3, 8}, "Family, Munich"});
        readsBack(home);
    }

    void oneResidentsExport()
    {
        const doc::HomeDocument home = defaultHome(true);
        const QByteArray ics = writeICalendar(home, {QStringLiteral("r01"), kWindow.from});
        QCOMPARE(ics.count("BEGIN:VEVENT"), qsizetype(resident(home, "r01").schedule.size()));
        QVERIFY(ics.contains("X-MUSB-RESIDENT:r01"));
        QVERIFY(!ics.contains("X-MUSB-RESIDENT:r02"));
        QVERIFY(ics.contains("TZID:Europe/Berlin"));
        QCOMPARE(QString::fromUtf8(writeCsv(home, QStringLiteral("r01"))).count(u'\n'),
                 qsizetype(resident(home, "r01").schedule.size() + 1));
    }

    void theDefaultHomesSchedulesReadBack()
    {
        const doc::HomeDocument home = defaultHome(true);
        readsBack(home);
    }

    void mappingJsonRoundTrip()
    {
        const CalendarMapping m = testMapping();
        QCOMPARE(m.residents.value(QStringLiteral("Knitting club")), (QStringList{"r01", "r02"}));
        QStringList errors;
        QCOMPARE(CalendarMapping::fromJson(m.toJson(), &errors), m);
        QVERIFY(errors.isEmpty());
        CalendarMapping::fromJson(QJsonObject{{"residents", QJsonObject{{"x", 3}}}, {"colour", "red"}}, &errors);
        QCOMPARE(errors.size(), 2);
    }

    void timeZoneIsAHomeParameter()
    {
        doc::HomeDocument d = defaultHome(true);
        QCOMPARE(timeZoneOf(d), QStringLiteral("Europe/Berlin"));
        const doc::LoadResult back = doc::parseHome(doc::serializeHome(d));
        QVERIFY(back.ok());
        QCOMPARE(timeZoneOf(*back.document), QStringLiteral("Europe/Berlin"));
        setTimeZone(d, {});
        QVERIFY(!timeZoneOf(d).isEmpty()); // the system's
    }

    void csvTemplateReads()
    {
        const ReadResult r = readCsv(csvTemplate(), QStringLiteral("template.csv"), {Date{2026, 3, 1}, 30});
        QVERIFY(r.problems.empty());
        QCOMPARE(r.entries.size(), size_t(3));
    }
};

QTEST_GUILESS_MAIN(TestScheduleImport)
#include "tst_scheduleimport.moc"
