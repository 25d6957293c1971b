#pragma once
// How the database subcommands (db …, detect, learn) reach the store: the --db option, with the
// user's own database when it is left out, and store faults as exit code 1.

#include "command/context.h"

#include "store/storeerror.h"

#include <memory>

namespace musb::store {
class Store;
}

namespace musb::command {

/// Declares --db DB (optional: the user's database, created and seeded with the default home on
/// first use) and, if withHome, --home NAME (required when parsed with requireHome()).
void addDatabaseOptions(Context &ctx, bool withHome);
/// What a subcommand does with the database.
enum class Access {
    Read,   ///< reads only
    Write,  ///< writes; the database must exist
    Create, ///< writes, creating the database if it does not exist
};

/// Opens --db (or the user's database) for access. Faults exit 1.
std::unique_ptr<store::Store> openStore(const Context &ctx, Access access = Access::Write);
/// --home NAME; a usage error when missing.
QString requireHome(const Context &ctx);

/// Runs work; a StoreError ends the run with exit 1 and its message.
template<typename Work>
auto storeCall(Work &&work) -> decltype(work())
{
    try {
        return work();
    } catch (const store::StoreError &error) {
        throw CommandExit::input(error.message());
    }
}

} // namespace musb::command
