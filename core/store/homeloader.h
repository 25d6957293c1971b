#pragma once
// Loading a home with what planning needs beside it — the day's detections, the learned behaviour
// L_l — from wherever it lives, and saving it back into its database: one workflow for `musb`
// (--db, a home file) and the studio (its own database, seeded with the default home).

#include "store.h"

#include "document/homedocument.h"
#include "document/homelocation.h"
#include "model/date.h"
#include "model/issue.h"

#include <memory>
#include <optional>
#include <vector>

namespace musb {
class LearnedBehaviour;
}

namespace musb::store {

/// A home read for planning.
struct LoadedHome final
{
    doc::HomeDocument document;
    doc::HomeLocation location;
    std::vector<Detection> detections;               ///< a database's detections of the date asked for
    std::shared_ptr<const LearnedBehaviour> learned; ///< a database's L_l (Eq. 5–6); null: uniform
    Issues warnings;                                 ///< validation warnings, kept for the caller to show

    const Home &home() const { return document.home; }
};

/// What reading a home gives before it is trusted: the home if it could be read, and every fault
/// (the file's, the database's, validation's of SPEC §3–§4).
struct HomeRead final
{
    std::optional<LoadedHome> home;
    Issues issues;
};

/// Reads homes from files and databases, and saves them back into databases.
class HomeLoader final
{
public:
    /// A home file, parsed and checked; validation goes on over a home with parse faults.
    static HomeRead readFile(const QString &path);
    /// Home `name` of database db — db empty: the user's own database (created and seeded with
    /// doc::defaultHomeFile() on first use); name empty: its first home — checked, with the
    /// detections of `detectionsOf` and, for a valid home, its L_l. A fault reading L_l is one
    /// of the issues; the home is still given.
    static HomeRead readDatabase(const QString &db, const QString &name, const std::optional<Date> &detectionsOf = {},
                                 const OpenOptions &options = {});
    /// The home at location as it is now (a file or a database home; nothing for Kind::None).
    static HomeRead read(const doc::HomeLocation &location, const std::optional<Date> &detectionsOf = {},
                         const OpenOptions &options = {});
    /// Saves document as the database home of location, in one transaction; returns where it
    /// lives now (its stored name may change with document's, its version does). Throws
    /// ConflictError if another workstation saved the home since location.version (SPEC §8),
    /// StoreError for every other fault.
    static doc::HomeLocation saveToDatabase(const doc::HomeDocument &document, const doc::HomeLocation &location);
    /// The user's own database, as messages name it.
    static QString defaultDatabase();

private:
    static std::unique_ptr<Store> open(const QString &db, const OpenOptions &options);
};

} // namespace musb::store
