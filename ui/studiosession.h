#pragma once
// What the studio had open when it last closed: the home's source (a file or a database) and
// the last search, so that a restart without a file continues where the user left off.

#include "model/home.h"

#include <QString>

#include <optional>

namespace musb::ui {

/// Reads and writes the session in QSettings ("session/…"); the window decides when.
class StudioSession final
{
public:
    struct Source
    {
        enum class Kind { None, File, Database };
        Kind kind = Kind::None;
        QString location; ///< a file path, or a database (SQLite file or postgresql:// URL, no password)
    };
    struct Search
    {
        Query query;          ///< find, date, start, deadline, from (detections are not kept)
        bool afterMinutes = true; ///< the deadline as "after N min" rather than "at HH:MM"
    };

    static void rememberFile(const QString &path);
    static void rememberDatabase(const QString &location);
    static Source lastSource();
    static void rememberSearch(const Search &search);
    static std::optional<Search> lastSearch();
};

} // namespace musb::ui
