#pragma once
// Importing schedules from calendar files into a home: the one workflow `musb schedule import`
// and the studio's import dialog share. It computes the home after the import and what changed;
// it never applies anything itself.

#include "calendarentry.h"
#include "calendarmapping.h"
#include "document/homedocument.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace musb::calendar {

/// One file to import: its name (a path; only the file name is remembered) and contents.
struct ImportSource final
{
    QString name;
    QByteArray bytes;
};

/// Reads a file for import; nullopt with *error when it cannot be read (or is over 16 MiB).
std::optional<ImportSource> readImportSource(const QString &path, QString *error);

struct ImportOptions final
{
    std::optional<CalendarMapping> mapping; ///< none: the home's own (musb.calendar)
    ImportWindow window;                    ///< the dates the import covers
};

/// One schedule item or absence the import adds, changes or removes.
struct ItemChange final
{
    enum class Kind { Added, Changed, Removed };
    Kind kind = Kind::Added;
    QString resident;     ///< id
    QString residentName;
    QString title;
    QString when;         ///< "2026-03-02", "mon thu", "daily", "2026-03-02…2026-03-04" (absence)
    QString detail;       ///< "10:00–11:00 in dining, may be disturbed" / "absent"
    QString uid;
    QString file;
};

/// A name or place of the files that matched nothing, with the first event that used it.
struct Unmatched final
{
    QString key;     ///< what to map: an e-mail, category or summary; a LOCATION
    QString summary;
    QString uid;
    QString date;
    int events = 0;
};

/// What an import would do; result is the home after it (only to be applied when ok()).
struct ImportPreview final
{
    doc::HomeDocument result;
    std::vector<ItemChange> changes;
    int unchanged = 0;     ///< items the files hold that the home already has
    int outsideWindow = 0; ///< events left out because they fall outside the window
    std::vector<Problem> problems;
    std::vector<Unmatched> unmatchedPeople; ///< events for nobody of the home (warnings)
    std::vector<Unmatched> unmatchedPlaces; ///< places of residents' events that match no region (errors)

    bool ok() const;
    int count(ItemChange::Kind kind) const;
    bool changesAnything() const { return !changes.empty(); }
};

/// The import of sources into home (SPEC §4 items with their source; see docs/calendars.md).
///
/// Items that came from the same file or UID before are replaced where they changed and removed
/// where they are gone or cancelled; items typed by hand (no source) are left alone, as is an
/// identical item the home already has. Dated items before the window are kept. The mapping used
/// is stored with the result.
ImportPreview previewImport(const doc::HomeDocument &home, const std::vector<ImportSource> &sources,
                            const ImportOptions &options);

} // namespace musb::calendar
