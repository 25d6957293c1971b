#pragma once
// What the store's home tables share: text and JSON columns, unknown members, prepared statements.

#include "connection.h"
#include "storeerror.h"

#include "document/homedocument.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>
#include <QVariant>

#include <vector>

namespace musb::store::tables {

using doc::HomeDocument;

/// Never a null QString: Qt SQL binds a null string as NULL, and these columns are NOT NULL.
inline QString nonNull(QString text)
{
    return text.isNull() ? QStringLiteral("") : text;
}

/// A std::string for a NOT NULL text column.
inline QString sqlText(const std::string &text)
{
    return nonNull(QString::fromStdString(text));
}

inline std::string ss(const QVariant &value)
{
    return value.toString().toStdString();
}

inline QVariant nullText()
{
    return QVariant(QMetaType::fromType<QString>());
}

inline QString compact(const QJsonObject &object)
{
    return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

inline QString compact(const QJsonArray &array)
{
    return QString::fromUtf8(QJsonDocument(array).toJson(QJsonDocument::Compact));
}

/// NULL for no unknown members, so that "none" and "an empty object" never blur.
inline QVariant objectColumn(const QJsonObject &object)
{
    return object.isEmpty() ? nullText() : QVariant(compact(object));
}

inline QVariant hashColumn(const QHash<QString, QJsonObject> &hash, const QString &key)
{
    const auto it = hash.constFind(key);
    return it == hash.constEnd() ? nullText() : QVariant(compact(*it));
}

[[noreturn]] inline void damaged(const QString &home, const QString &what)
{
    throw StoreError(StoreError::Kind::Damaged, QStringLiteral("home \"%1\" in the database: %2").arg(home, what));
}

inline QJsonDocument parseJson(const QVariant &column, const QString &home, const QString &what)
{
    QJsonParseError error;
    QJsonDocument document = QJsonDocument::fromJson(column.toString().toUtf8(), &error);
    if (error.error != QJsonParseError::NoError)
        damaged(home, what + QStringLiteral(" is not valid JSON (") + error.errorString() + u')');
    return document;
}

inline QJsonObject objectFrom(const QVariant &column, const QString &home, const QString &what)
{
    if (column.isNull())
        return {};
    const QJsonDocument document = parseJson(column, home, what);
    if (!document.isObject())
        damaged(home, what + QStringLiteral(" is not a JSON object"));
    return document.object();
}

inline QJsonArray arrayFrom(const QVariant &column, const QString &home, const QString &what)
{
    const QJsonDocument document = parseJson(column, home, what);
    if (!document.isArray())
        damaged(home, what + QStringLiteral(" is not a JSON array"));
    return document.array();
}

/// Reads [[a, b], …] of numbers.
inline std::vector<std::pair<double, double>> pairsFrom(const QVariant &column, const QString &home, const QString &what)
{
    std::vector<std::pair<double, double>> pairs;
    for (const QJsonValue &item : arrayFrom(column, home, what)) {
        const QJsonArray pair = item.toArray();
        if (pair.size() != 2 || !pair[0].isDouble() || !pair[1].isDouble())
            damaged(home, what + QStringLiteral(" holds something else than pairs of numbers"));
        pairs.emplace_back(pair[0].toDouble(), pair[1].toDouble());
    }
    return pairs;
}

inline QString polygonText(const Polygon &polygon)
{
    QJsonArray ring;
    for (const Point &p : polygon.outer())
        ring.append(QJsonArray{p.x(), p.y()});
    return compact(ring);
}

inline QString windowsText(const std::vector<TimeWindow> &windows)
{
    QJsonArray array;
    for (const TimeWindow &w : windows)
        array.append(QJsonArray{w.start, w.end});
    return compact(array);
}

/// Runs a prepared statement with values bound in order.
inline void run(const Connection &c, QSqlQuery &query, const QVariantList &values)
{
    for (int i = 0; i < values.size(); ++i)
        query.bindValue(i, values[i]);
    c.exec(query);
}

/// An optional object column (NULL: none) into extras[key].
inline void readExtra(QHash<QString, QJsonObject> &extras, const QString &key, const QVariant &column, const QString &home,
               const QString &what)
{
    if (!column.isNull())
        extras.insert(key, objectFrom(column, home, what));
}

/// A feature's extras (of the feature, its properties, its geometry): three columns from `first` on.
inline void readFeatureExtras(const QSqlQuery &q, int first, const QString &key, HomeDocument &d, const QString &home,
                       const QString &what)
{
    readExtra(d.extraFeature, key, q.value(first), home, what);
    readExtra(d.extraFeatureProperties, key, q.value(first + 1), home, what);
    readExtra(d.extraGeometry, key, q.value(first + 2), home, what);
}

/// The entries "owner#0" … "owner#count-1" of an extra hash as {index: {…}} (NULL: none).
inline QVariant indexedExtras(const QHash<QString, QJsonObject> &hash, const std::string &owner, size_t count)
{
    QJsonObject byIndex;
    for (size_t i = 0; i < count; ++i) {
        const auto it = hash.constFind(HomeDocument::itemKey(owner, qsizetype(i)));
        if (it != hash.constEnd())
            byIndex.insert(QString::number(i), *it);
    }
    return objectColumn(byIndex);
}

/// The reverse of indexedExtras: {index: {…}} into hash["owner#index"].
inline void readIndexedExtras(QHash<QString, QJsonObject> &hash, const std::string &owner, const QJsonObject &byIndex)
{
    for (auto it = byIndex.constBegin(); it != byIndex.constEnd(); ++it)
        hash.insert(HomeDocument::itemKey(owner, it.key().toLongLong()), it.value().toObject());
}

} // namespace musb::store::tables
