#pragma once
// Small helpers the home file reader's parts share: unknown members, quoting, short values.

#include <QHash>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <initializer_list>

namespace musb::doc {

QString describeJsonType(const QJsonValue &v);

inline QString quote(const QString &s) { return QLatin1Char('"') + s + QLatin1Char('"'); }

/// The members of o that the reader did not understand, to be written back verbatim.
inline QJsonObject unknownMembers(const QJsonObject &o, std::initializer_list<const char *> known)
{
    QJsonObject extra = o;
    for (const char *k : known)
        extra.remove(QLatin1String(k));
    return extra;
}

/// Stores extra under key unless it is empty (empty objects are never stored).
inline void keep(QHash<QString, QJsonObject> &hash, const QString &key, const QJsonObject &extra)
{
    if (!extra.isEmpty())
        hash.insert(key, extra);
}

/// A value for a message: a string quoted and cut at 40 characters, a number, or its type.
inline QString shortValue(const QJsonValue &v)
{
    if (v.isString()) {
        const QString s = v.toString();
        return quote(s.size() > 40 ? s.left(40) + QStringLiteral("…") : s);
    }
    if (v.isDouble())
        return QString::number(v.toDouble());
    if (v.isBool())
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    return describeJsonType(v);
}

} // namespace musb::doc
