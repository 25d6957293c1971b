#pragma once
// The RAII transaction guard: every edit of the store is one transaction.

namespace musb::store {

class Connection;

/// Begins a transaction; rolls it back on destruction unless commit() was called, so that an
/// exception (or a crash: the database does it then) never leaves half a change.
class Transaction final
{
public:
    enum class Mode {
        Write, ///< SQLite: BEGIN IMMEDIATE (takes the write lock now, waits for another writer)
        Read,  ///< one consistent snapshot for several SELECTs
    };

    explicit Transaction(const Connection &connection, Mode mode = Mode::Write);
    ~Transaction();
    Transaction(const Transaction &) = delete;
    Transaction &operator=(const Transaction &) = delete;

    void commit();

private:
    const Connection &m_connection;
    bool m_open = true;
};

} // namespace musb::store
