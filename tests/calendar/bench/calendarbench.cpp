// Times importing a 500-event calendar into the default home: reading with libical, matching,
// merging and checking conflicts (previewImport), median of repeated runs.

#include "calendar/calendarmapping.h"
#include "calendar/scheduleimport.h"
#include "document/homefile.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>

#include <algorithm>
#include <vector>

using namespace musb;
using namespace musb::calendar;

namespace {

/// 500 VEVENTs for the default home's 25 residents: 300 single appointments over four weeks,
/// 150 weekly rules (half of them with an EXDATE, so expanded), 25 group events, 25 absences.
QByteArray generatedCalendar(const doc::HomeDocument &home)
{
    QByteArray ics = "BEGIN:VCALENDAR\r\nVERSION:2.0\r\nPRODID:-//musb//calendar bench//EN\r\n";
    const auto &residents = home.home.residents;
    const auto event = [&](int n, const QByteArray &body) {
        ics += "BEGIN:VEVENT\r\nUID:bench-" + QByteArray::number(n) + "@musb\r\nDTSTAMP:20260301T000000Z\r\n" + body
               + "END:VEVENT\r\n";
    };
    const auto two = [](int v) { return QByteArray::number(v).rightJustified(2, '0'); };
    int n = 0;
    for (int i = 0; i < 300; ++i, ++n) { // one a day per resident, 12 days, 20:00–22:00 is free
        const auto &p = residents[size_t(i % 25)];
        const int day = 2 + i / 25;
        const int minute = 20 * 60 + (i % 4) * 30;
        event(n, "SUMMARY:Visit " + QByteArray::fromStdString(p.name) + "\r\nDTSTART:202603" + two(day) + "T"
                     + two(minute / 60) + two(minute % 60) + "00\r\nDURATION:PT20M\r\nLOCATION:Family visit room\r\n");
    }
    for (int i = 0; i < 150; ++i, ++n) { // 06:00–07:55, six slots per resident
        const auto &p = residents[size_t(i % 25)];
        const int minute = 6 * 60 + (i / 25) * 20;
        QByteArray body = "SUMMARY:Exercise " + QByteArray::fromStdString(p.name) + "\r\nDTSTART:20260105T"
                          + two(minute / 60) + two(minute % 60) + "00\r\nDURATION:PT15M\r\nRRULE:FREQ=WEEKLY;BYDAY=MO,WE,FR\r\n";
        if (i % 2)
            body += "EXDATE:20260311T" + two(minute / 60) + two(minute % 60) + "00\r\n";
        event(n, body);
    }
    for (int i = 0; i < 25; ++i, ++n)
        event(n, "SUMMARY:Concert\r\nCATEGORIES:Everyone\r\nDTSTART:202603" + two(2 + i) +
                     "T223000\r\nDTEND:202603" + two(2 + i) + "T233000\r\nLOCATION:Dining hall\r\n");
    for (int i = 0; i < 25; ++i, ++n)
        event(n, "SUMMARY:Away – " + QByteArray::fromStdString(residents[size_t(i)].name)
                     + "\r\nDTSTART;VALUE=DATE:20260320\r\nDTEND;VALUE=DATE:20260322\r\n");
    return ics + "END:VCALENDAR\r\n";
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QTextStream out(stdout);
    doc::HomeDocument home = *doc::loadHomeFile(QStringLiteral(MUSB_FLOORPLANS "/default-home.json")).document;
    setTimeZone(home, QStringLiteral("Europe/Berlin"));
    for (Resident &p : home.home.residents)
        p.schedule.clear();
    home.extraScheduleItem.clear();
    CalendarMapping mapping;
    mapping.everyone << QStringLiteral("Everyone");
    const std::vector<ImportSource> sources{{QStringLiteral("bench.ics"), generatedCalendar(home)}};
    const ImportOptions options{mapping, {Date{2026, 3, 2}, 28}};

    constexpr int kRuns = 21;
    std::vector<double> ms;
    ImportPreview preview;
    for (int run = 0; run < kRuns; ++run) {
        QElapsedTimer timer;
        timer.start();
        preview = previewImport(home, sources, options);
        ms.push_back(double(timer.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    int items = 0;
    for (const Resident &p : preview.result.home.residents)
        items += int(p.schedule.size() + p.absent.size());
    out << "import of 500 events (" << sources[0].bytes.size() / 1024 << " KiB) into the default home: "
        << items << " items, " << preview.problems.size() << " problems; median " << ms[kRuns / 2] << " ms, min "
        << ms.front() << " ms, max " << ms.back() << " ms over " << kRuns << " runs (target 200 ms)\n";
    for (const Problem &p : preview.problems)
        if (p.isError())
            out << "  " << p.text() << '\n';
    return preview.ok() ? 0 : 1;
}
