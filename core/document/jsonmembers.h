#pragma once
// Small helpers the home file reader's parts share: unknown members, quoting, short values.

#include <QHash>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include "model/issuetext.h"

#include <initializer_list>

namespace musb::doc {

QString describeJsonType(const QJsonValue &v);
/// describeJsonType() as a template: "a string", "a number", … in the studio's language.
musb::IssueText jsonType(const QJsonValue &v);

/// Text for an issue's template as it is: a value, id or member name copied from the file.
inline musb::IssueArg words(const QString &s) { return musb::issuearg::words(s.toStdString()); }
/// A feature's id in quotes (the studio shows its name).
inline musb::IssueArg quotedId(const QString &id) { return musb::issuearg::quoted(id.toStdString()); }
inline musb::IssueArg jsonTypeArg(const QJsonValue &v) { return musb::issuearg::text(jsonType(v)); }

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

/// shortValue() for an issue's template: the value as the file has it, or its type in words.
inline musb::IssueArg shortValueArg(const QJsonValue &v)
{
    return v.isString() || v.isDouble() || v.isBool() ? words(shortValue(v)) : jsonTypeArg(v);
}

} // namespace musb::doc
