#include "learnedtable.h"

#include "connection.h"

#include <QByteArray>
#include <QSqlQuery>
#include <QtEndian>

#include <cmath>
#include <limits>
#include <unordered_map>

namespace musb::store {

namespace {

constexpr double kNotLearned = std::numeric_limits<double>::quiet_NaN();

/// One region's column of a table: slotCount little-endian doubles.
QByteArray encodeColumn(const Matrix &table, int column, const std::vector<bool> &learned)
{
    QByteArray bytes(table.rows() * qsizetype(sizeof(double)), Qt::Uninitialized);
    auto *out = reinterpret_cast<uchar *>(bytes.data());
    for (Eigen::Index k = 0; k < table.rows(); ++k)
        qToLittleEndian<double>(learned[size_t(k)] ? table(k, column) : kNotLearned, out + k * 8);
    return bytes;
}

void decodeColumn(const QByteArray &bytes, Matrix &table, int column)
{
    const auto *in = reinterpret_cast<const uchar *>(bytes.constData());
    for (Eigen::Index k = 0; k < table.rows(); ++k)
        table(k, column) = qFromLittleEndian<double>(in + k * 8);
}

/// A slot with some stored value is learned: fill the regions without one with the uniform value
/// and normalise (exact when the floor did not change); a slot with none is uniform.
std::vector<bool> completeSlots(Matrix &table)
{
    const Eigen::Index regions = table.cols();
    std::vector<bool> learned(size_t(table.rows()), false);
    for (Eigen::Index k = 0; k < table.rows(); ++k) {
        auto row = table.row(k);
        learned[size_t(k)] = row.unaryExpr([](double v) { return std::isfinite(v) ? 1.0 : 0.0; }).sum() > 0;
        row = row.unaryExpr([&](double v) { return std::isfinite(v) && v >= 0 ? v : 1.0 / double(regions); });
        const double sum = row.sum();
        if (learned[size_t(k)] && sum > 0)
            row /= sum;
    }
    return learned;
}

} // namespace

LearnedState LearnedTable::read(qint64 homeId, const Home &home) const
{
    const int regions = int(home.regions.size());
    LearnedState state{LearnedBehaviour(regions, home.params.learnedSlot), {}};
    if (regions == 0)
        return state;
    std::unordered_map<std::string, int> regionIndex;
    for (int r = 0; r < regions; ++r)
        regionIndex.emplace(home.regions[size_t(r)].id, r);
    const int slotCount = state.behaviour.slotCount();
    const qsizetype expectedBytes = qsizetype(slotCount) * qsizetype(sizeof(double));

    std::map<std::string, Matrix> tables;
    QSqlQuery q = m_connection.exec(
        QStringLiteral("SELECT resident, region, slot_seconds, slot_values FROM learned WHERE home_id = ?"), {homeId});
    while (q.next()) {
        const std::string resident = q.value(0).toString().toStdString();
        const auto region = regionIndex.find(q.value(1).toString().toStdString());
        const QByteArray values = q.value(3).toByteArray();
        if (!home.findResident(resident) || region == regionIndex.end()
            || q.value(2).toDouble() != home.params.learnedSlot || values.size() != expectedBytes)
            continue; // a resident or room gone, or another slot length: not this floor's knowledge
        auto [it, inserted] = tables.try_emplace(resident);
        if (inserted)
            it->second = Matrix::Constant(slotCount, regions, kNotLearned);
        decodeColumn(values, it->second, region->second);
    }
    for (auto &[resident, table] : tables) {
        std::vector<bool> learned = completeSlots(table);
        state.behaviour.setTable(resident, std::move(table));
        state.learnedSlots.emplace(resident, std::move(learned));
    }
    return state;
}

void LearnedTable::write(qint64 homeId, const Home &home, const LearnedState &state, const std::string &resident) const
{
    const QString key = QString::fromStdString(resident);
    m_connection.exec(QStringLiteral("DELETE FROM learned WHERE home_id = ? AND resident = ?"), {homeId, key});
    const auto learned = state.learnedSlots.find(resident);
    if (learned == state.learnedSlots.end())
        return;
    const Matrix table = state.behaviour.table(resident);
    QSqlQuery insert = m_connection.prepare(QStringLiteral(
        "INSERT INTO learned (home_id, resident, region, slot_seconds, slot_values) VALUES (?, ?, ?, ?, ?)"));
    for (int r = 0; r < int(home.regions.size()); ++r) {
        insert.bindValue(0, homeId);
        insert.bindValue(1, key);
        insert.bindValue(2, QString::fromStdString(home.regions[size_t(r)].id));
        insert.bindValue(3, home.params.learnedSlot);
        insert.bindValue(4, encodeColumn(table, r, learned->second));
        m_connection.exec(insert);
    }
}

} // namespace musb::store
