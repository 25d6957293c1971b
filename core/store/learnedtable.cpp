#include "learnedtable.h"

#include "connection.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>
#include <QtEndian>

#include <cmath>
#include <limits>
#include <unordered_map>

namespace musb::store {

namespace {

/// For each stored region (the row's JSON array of ids), its index in home, or -1 if it is gone.
std::vector<int> columnsOf(const QString &regionsJson, const std::unordered_map<std::string, int> &index)
{
    std::vector<int> columns;
    for (const QJsonValue &id : QJsonDocument::fromJson(regionsJson.toUtf8()).array()) {
        const auto it = index.find(id.toString().toStdString());
        columns.push_back(it == index.end() ? -1 : it->second);
    }
    return columns;
}

/// A stored slot onto the home's regions: regions without a value (new rooms) take the uniform
/// value, and the slot is normalised again — the identity when the floor did not change.
void restoreSlot(Eigen::Ref<RowVector> row, const uchar *values, const std::vector<int> &columns)
{
    const double uniform = 1.0 / double(row.size());
    row.setConstant(std::numeric_limits<double>::quiet_NaN());
    for (size_t j = 0; j < columns.size(); ++j)
        if (columns[j] >= 0)
            row[columns[j]] = qFromLittleEndian<double>(values + j * sizeof(double));
    row = row.unaryExpr([uniform](double v) { return std::isfinite(v) && v >= 0 ? v : uniform; });
    row /= row.sum();
}

QString regionsJson(const Home &home)
{
    QJsonArray ids;
    for (const Region &r : home.regions)
        ids.append(QString::fromStdString(r.id));
    return QString::fromUtf8(QJsonDocument(ids).toJson(QJsonDocument::Compact));
}

} // namespace

LearnedState LearnedTable::read(qint64 homeId, const Home &home) const
{
    LearnedState state{LearnedBehaviour(home), {}, {}};
    if (home.regions.empty())
        return state;
    std::unordered_map<std::string, int> regionIndex;
    for (int r = 0; r < int(home.regions.size()); ++r)
        regionIndex.emplace(home.regions[size_t(r)].id, r);
    readTables(homeId, home, regionIndex, std::nullopt, state);
    for (int w = 0; w < 7; ++w)
        readTables(homeId, home, regionIndex, Weekday(w), state);
    const std::array<int, 7> days = daysSeen(homeId);
    for (int w = 0; w < 7; ++w)
        state.behaviour.setDaysSeen(Weekday(w), days[size_t(w)]);
    return state;
}

std::array<int, 7> LearnedTable::daysSeen(qint64 homeId) const
{
    // A weekday is seen on the days learned into its tables (not those an older program learned).
    QSqlQuery q = m_connection.exec(QStringLiteral("SELECT day FROM learned_days WHERE home_id = ? AND weekday_learned = 1"),
                                    {homeId});
    std::array<int, 7> days{};
    while (q.next())
        if (const std::optional<Date> day = Date::parse(q.value(0).toString().toStdString()))
            ++days[size_t(day->weekday())];
    return days;
}

void LearnedTable::readTables(qint64 homeId, const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                              std::optional<Weekday> weekday, LearnedState &state) const
{
    const int regions = int(home.regions.size());
    const int slotCount = state.behaviour.slotCount();

    QSqlQuery q = weekday ? m_connection.exec(QStringLiteral("SELECT resident, slot_seconds, regions, slot_indices, slot_values "
                                                             "FROM learned_weekdays WHERE home_id = ? AND weekday = ?"),
                                              {homeId, int(*weekday)})
                          : m_connection.exec(QStringLiteral("SELECT resident, slot_seconds, regions, slot_indices, slot_values "
                                                             "FROM learned WHERE home_id = ?"),
                                              {homeId});
    while (q.next()) {
        const std::string resident = q.value(0).toString().toStdString();
        if (!home.findResident(resident) || q.value(1).toDouble() != home.params.learnedSlot)
            continue; // a resident gone, or another slot length: not this home's knowledge any more
        const std::vector<int> columns = columnsOf(q.value(2).toString(), regionIndex);
        const QByteArray slotIndices = q.value(3).toByteArray();
        const QByteArray values = q.value(4).toByteArray();
        const qsizetype slotBytes = qsizetype(columns.size() * sizeof(double));
        if (values.size() != slotIndices.size() / 2 * slotBytes)
            continue; // not of this layout
        Matrix table = Matrix::Constant(slotCount, regions, 1.0 / regions);
        std::vector<bool> learned(size_t(slotCount), false);
        const auto *slot = reinterpret_cast<const uchar *>(slotIndices.constData());
        const auto *value = reinterpret_cast<const uchar *>(values.constData());
        for (qsizetype i = 0; i < slotIndices.size() / 2; ++i) {
            const int k = qFromLittleEndian<quint16>(slot + 2 * i);
            if (k < slotCount) {
                restoreSlot(table.row(k), value + i * slotBytes, columns);
                learned[size_t(k)] = true;
            }
        }
        if (weekday) {
            state.behaviour.setWeekdayTable(resident, *weekday, std::move(table));
            state.weekdaySlots[size_t(*weekday)].emplace(resident, std::move(learned));
        } else {
            state.behaviour.setTable(resident, std::move(table));
            state.learnedSlots.emplace(resident, std::move(learned));
        }
    }
}

void LearnedTable::write(qint64 homeId, const Home &home, const LearnedState &state, const std::string &resident) const
{
    const QString key = QString::fromStdString(resident);
    m_connection.exec(QStringLiteral("DELETE FROM learned WHERE home_id = ? AND resident = ?"), {homeId, key});
    m_connection.exec(QStringLiteral("DELETE FROM learned_weekdays WHERE home_id = ? AND resident = ?"), {homeId, key});
    if (const auto learned = state.learnedSlots.find(resident); learned != state.learnedSlots.end())
        writeTable(homeId, home, state.behaviour.table(resident), learned->second, resident, std::nullopt);
    for (int w = 0; w < 7; ++w) {
        const LearnedState::Slots &kept = state.weekdaySlots[size_t(w)];
        if (const auto learned = kept.find(resident); learned != kept.end())
            writeTable(homeId, home, state.behaviour.weekdayTable(resident, Weekday(w)), learned->second, resident,
                       Weekday(w));
    }
}

void LearnedTable::writeTable(qint64 homeId, const Home &home, const Matrix &table, const std::vector<bool> &learnedSlots,
                              const std::string &resident, std::optional<Weekday> weekday) const
{
    QByteArray slotIndices, values;
    for (Eigen::Index k = 0; k < table.rows(); ++k) {
        if (!learnedSlots[size_t(k)])
            continue;
        uchar slot[2];
        qToLittleEndian<quint16>(quint16(k), slot);
        slotIndices.append(reinterpret_cast<const char *>(slot), 2);
        for (Eigen::Index r = 0; r < table.cols(); ++r) {
            uchar v[sizeof(double)];
            qToLittleEndian<double>(table(k, r), v);
            values.append(reinterpret_cast<const char *>(v), sizeof v);
        }
    }
    if (slotIndices.isEmpty())
        return;
    const QString key = QString::fromStdString(resident);
    if (weekday)
        m_connection.exec(QStringLiteral("INSERT INTO learned_weekdays (home_id, resident, weekday, slot_seconds, regions, "
                                         "slot_indices, slot_values) VALUES (?, ?, ?, ?, ?, ?, ?)"),
                          {homeId, key, int(*weekday), home.params.learnedSlot, regionsJson(home), slotIndices, values});
    else
        m_connection.exec(QStringLiteral("INSERT INTO learned (home_id, resident, slot_seconds, regions, slot_indices, "
                                         "slot_values) VALUES (?, ?, ?, ?, ?, ?)"),
                          {homeId, key, home.params.learnedSlot, regionsJson(home), slotIndices, values});
}

} // namespace musb::store
