#pragma once
// Deterministic, readable JSON text: members in a fixed order, coordinate arrays and small flat
// objects on one line (QJsonDocument::Indented puts every number on its own line).

#include <QByteArray>
#include <QJsonValue>
#include <QStringList>

namespace musb::doc {

/// Writes a QJsonValue tree as indented UTF-8 JSON with a caller-given member order.
class JsonWriter final
{
public:
    /// Members named in order come first, in that order; all others follow alphabetically.
    explicit JsonWriter(QStringList order, int lineWidth = 120);

    QByteArray write(const QJsonValue &value) const;

    /// The shortest text that reads back as the same double ("12", "0.35", "0.03333333333333333").
    static QByteArray number(double value);
    static QByteArray quoted(const QString &text);

private:
    void value(QByteArray &out, const QJsonValue &v, int indent) const;
    void object(QByteArray &out, const QJsonObject &o, int indent) const;
    void array(QByteArray &out, const QJsonArray &a, int indent) const;
    QByteArray inlineText(const QJsonValue &v) const;
    bool fitsOnOneLine(const QJsonObject &o) const;
    QStringList orderedKeys(const QJsonObject &o) const;

    QStringList m_order;
    int m_lineWidth;
};

} // namespace musb::doc
