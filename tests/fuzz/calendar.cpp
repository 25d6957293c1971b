// Fuzzes the schedule import (SPEC §4, issue 16): an iCalendar file (libical) or a CSV sheet from
// the input, read and imported into the default home, gives entries and problems that each say
// what is wrong, never a crash; an import without errors leaves a home without errors.
// Input: the file's bytes; iCalendar when they look like it, CSV otherwise.

#include "fuzzsupport.h"

#include "calendar/csvschedule.h"
#include "calendar/icalendarreader.h"
#include "calendar/scheduleimport.h"
#include "document/homefile.h"

using namespace musb;

namespace {

const calendar::ImportWindow kWindow{Date{2026, 3, 2}, 35};

void checkRead(const calendar::ReadResult &read)
{
    for (const calendar::Problem &problem : read.problems)
        fuzz::require(!problem.message.isEmpty(), "every problem of a file says what is wrong");
    for (const calendar::CalendarEntry &entry : read.entries) {
        if (entry.kind == calendar::CalendarEntry::Kind::Appointment)
            fuzz::require(entry.start >= 0 && entry.start < entry.end && entry.end <= 24 * 3600,
                          "an appointment starts before it ends, inside the day");
        else
            fuzz::require(!(entry.to < entry.from), "an absence ends on or after its first day");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes = fuzz::bytesOf(data, size);
    const bool ics = calendar::looksLikeICalendar(bytes);
    const QString name = ics ? QStringLiteral("fuzz.ics") : QStringLiteral("fuzz.csv");
    checkRead(ics ? calendar::readICalendar(bytes, name, QStringLiteral("Europe/Berlin"), kWindow)
                  : calendar::readCsv(bytes, name, kWindow));

    calendar::ImportOptions options;
    options.window = kWindow;
    const calendar::ImportPreview preview =
        calendar::previewImport(fuzz::defaultHome(), {calendar::ImportSource{name, bytes}}, options);
    for (const calendar::Problem &problem : preview.problems)
        fuzz::require(!problem.message.isEmpty(), "every problem of an import says what is wrong");
    if (!preview.ok())
        return 0;
    const Issues checked = doc::checkHome(preview.result);
    for (const Issue &issue : checked)
        if (issue.isError())
            std::fprintf(stderr, "after the import: %s: %s\n", issue.feature.c_str(), issue.message.c_str());
    fuzz::require(!hasErrors(checked), "an import without errors leaves a valid home");
    return 0;
}
