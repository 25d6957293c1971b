#pragma once
// A care home's database for the robot link's tests: a SQLite file holding the default home.

#include "linktesthelpers.h"

#include "store/store.h"

#include <QString>

namespace musb::test {

/// Creates the database `file` with the default home in it, kept as long as the tests' fixed date
/// needs (it would be purged as personal data otherwise); returns the home's name there.
inline QString databaseWithDefaultHome(const QString &file)
{
    store::OpenOptions open;
    open.create = true;
    store::Store db(file, open);
    db.setRetentionDays(36500);
    const doc::HomeDocument document = doc::documentFor(defaultHome());
    db.importHome(document);
    return QString::fromStdString(document.home.name);
}

} // namespace musb::test
