#pragma once
// The versioned schema: the shipped scripts schema/vN.sql and the upgrade from any older version.

#include "location.h"

#include <QString>
#include <QStringList>

namespace musb::store {

class Connection;

/// The schema versions this program knows, and the migration of a database to the latest one.
class Schema final
{
public:
    /// The highest shipped script vN.sql.
    static int latest();
    /// The statements of vN.sql for a backend, placeholders expanded; empty if there is none.
    static QStringList statements(int version, Backend backend);

    /// The database's version: 0 for an empty database. Throws StoreError (Damaged) for a
    /// database that holds tables but is not M-USB Studio's.
    static int version(const Connection &connection);
    /// Brings the database to latest() in one transaction: creates it when empty (only if create),
    /// upgrades an older one, refuses a newer one (Kind::Newer) and leaves it untouched. Returns
    /// the version it found (0: created).
    static int migrate(const Connection &connection, bool create);

    static constexpr const char *kMetaTable = "musb_meta";
};

} // namespace musb::store
