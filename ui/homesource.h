#pragma once
// Where the studio's home comes from when no file is named: the care home's database, else the
// default home file.

#include "document/homedocument.h"

#include <QString>

#include <memory>
#include <optional>

namespace musb {
class LearnedBehaviour;
}

namespace musb::ui {

/// The default database (SQLite in the user's data folder, seeded with the default home) and the
/// default home file, behind one small interface so that the window does not care which exists.
class HomeSource final
{
public:
    /// The first home of the default database, created and seeded on first use; nullopt (and
    /// *error) when this build has no database or it cannot be opened.
    static std::optional<doc::HomeDocument> loadDefaultDatabase(QString *error);
    /// Writes the whole document to the default database in one transaction. *conflict (if
    /// given) is set when another workstation saved the home since it was opened (SPEC §8).
    static bool saveToDefaultDatabase(const doc::HomeDocument &document, QString *error, bool *conflict = nullptr);
    /// L_l learned for the home last opened from the default database (null: none or no store).
    static std::shared_ptr<const LearnedBehaviour> learnedForOpened(const Home &home);
    /// The home last opened from the default database, as stored now (after a refused save).
    static std::optional<doc::HomeDocument> reloadFromDefaultDatabase(QString *error);
    static QString defaultDatabasePath();
    /// floorplans/default-home.json next to the sources or installed; empty if neither exists.
    static QString defaultHomeFile();
};

} // namespace musb::ui
