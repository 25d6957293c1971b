#include "transaction.h"

#include "connection.h"

namespace musb::store {

namespace {

QString beginStatement(const Connection &connection, Transaction::Mode mode)
{
    if (connection.isSqlite())
        return mode == Transaction::Mode::Write ? QStringLiteral("BEGIN IMMEDIATE") : QStringLiteral("BEGIN DEFERRED");
    return mode == Transaction::Mode::Write ? QStringLiteral("BEGIN")
                                            : QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY");
}

} // namespace

Transaction::Transaction(const Connection &connection, Mode mode)
    : m_connection(connection)
{
    m_connection.exec(beginStatement(connection, mode));
}

Transaction::~Transaction()
{
    if (!m_open)
        return;
    try {
        m_connection.exec(QStringLiteral("ROLLBACK"));
    } catch (...) {
        // The connection is gone or the transaction already ended: nothing was committed.
    }
}

void Transaction::commit()
{
    m_connection.exec(QStringLiteral("COMMIT"));
    m_open = false;
}

} // namespace musb::store
