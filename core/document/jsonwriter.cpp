#include "jsonwriter.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace musb::doc {

namespace {

/// A scalar, or an array whose every element passes `element`: no object at this level.
bool scalarOrArrayOf(const QJsonValue &v, bool (*element)(const QJsonValue &))
{
    if (v.isObject())
        return false;
    if (!v.isArray())
        return true;
    const QJsonArray a = v.toArray();
    return std::all_of(a.begin(), a.end(), element);
}

bool isScalar(const QJsonValue &v)
{
    return !v.isArray() && !v.isObject();
}

/// Arrays with no object anywhere inside (positions, rings, id lists) stay on one line.
bool isFlat(const QJsonValue &v)
{
    return scalarOrArrayOf(v, isFlat);
}

/// A scalar or an array of scalars: what a one-line object may hold (not a ring).
bool isShallow(const QJsonValue &v)
{
    return scalarOrArrayOf(v, isScalar);
}

void newline(QByteArray &out, int indent)
{
    out += '\n';
    out += QByteArray(indent * 2, ' ');
}

} // namespace

JsonWriter::JsonWriter(QStringList order, int lineWidth)
    : m_order(std::move(order))
    , m_lineWidth(lineWidth)
{}

QByteArray JsonWriter::write(const QJsonValue &v) const
{
    QByteArray out;
    value(out, v, 0);
    out += '\n';
    return out;
}

QByteArray JsonWriter::number(double v)
{
    if (!std::isfinite(v))
        return "null"; // JSON has no NaN or infinity; reading it back reports the fault
    if (v == 0)
        return "0"; // also for -0
    if (std::abs(v) < 1e15 && v == std::trunc(v))
        return QByteArray::number(static_cast<qint64>(v));
    return QByteArray::number(v, 'g', QLocale::FloatingPointShortest);
}

QByteArray JsonWriter::quoted(const QString &text)
{
    QString out = QStringLiteral("\"");
    for (const QChar c : text) {
        switch (c.unicode()) {
        case u'"': out += QLatin1String("\\\""); break;
        case u'\\': out += QLatin1String("\\\\"); break;
        case u'\n': out += QLatin1String("\\n"); break;
        case u'\r': out += QLatin1String("\\r"); break;
        case u'\t': out += QLatin1String("\\t"); break;
        case u'\b': out += QLatin1String("\\b"); break;
        case u'\f': out += QLatin1String("\\f"); break;
        default:
            if (c.unicode() < 0x20)
                out += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
            else
                out += c; // surrogate pairs stay together and become UTF-8 below
        }
    }
    out += QLatin1Char('"');
    return out.toUtf8();
}

void JsonWriter::value(QByteArray &out, const QJsonValue &v, int indent) const
{
    if (v.isObject())
        object(out, v.toObject(), indent);
    else if (v.isArray())
        array(out, v.toArray(), indent);
    else
        out += inlineText(v);
}

void JsonWriter::object(QByteArray &out, const QJsonObject &o, int indent) const
{
    if (o.isEmpty()) {
        out += "{}";
        return;
    }
    if (fitsOnOneLine(o)) {
        out += inlineText(o);
        return;
    }
    out += '{';
    const QStringList keys = orderedKeys(o);
    for (qsizetype i = 0; i < keys.size(); ++i) {
        newline(out, indent + 1);
        out += quoted(keys[i]) + ": ";
        value(out, o.value(keys[i]), indent + 1);
        if (i + 1 < keys.size())
            out += ',';
    }
    newline(out, indent);
    out += '}';
}

void JsonWriter::array(QByteArray &out, const QJsonArray &a, int indent) const
{
    if (a.isEmpty() || isFlat(a)) {
        out += inlineText(a);
        return;
    }
    out += '[';
    for (qsizetype i = 0; i < a.size(); ++i) {
        newline(out, indent + 1);
        value(out, a.at(i), indent + 1);
        if (i + 1 < a.size())
            out += ',';
    }
    newline(out, indent);
    out += ']';
}

QByteArray JsonWriter::inlineText(const QJsonValue &v) const
{
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: return number(v.toDouble());
    case QJsonValue::String: return quoted(v.toString());
    case QJsonValue::Array: {
        QByteArray out = "[";
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i)
            out += (i ? ", " : "") + inlineText(a.at(i));
        return out + ']';
    }
    case QJsonValue::Object: {
        QByteArray out = "{";
        const QJsonObject o = v.toObject();
        const QStringList keys = orderedKeys(o);
        for (qsizetype i = 0; i < keys.size(); ++i)
            out += (i ? ", " : "") + quoted(keys[i]) + ": " + inlineText(o.value(keys[i]));
        return out + '}';
    }
    }
    return "null";
}

bool JsonWriter::fitsOnOneLine(const QJsonObject &o) const
{
    if (!std::all_of(o.begin(), o.end(), [](const QJsonValue &v) { return isShallow(v); }))
        return false;
    return inlineText(o).size() <= m_lineWidth;
}

QStringList JsonWriter::orderedKeys(const QJsonObject &o) const
{
    QStringList keys = o.keys(); // alphabetical
    std::stable_sort(keys.begin(), keys.end(), [this](const QString &a, const QString &b) {
        const auto rank = [this](const QString &k) {
            const qsizetype i = m_order.indexOf(k);
            return i < 0 ? m_order.size() : i;
        };
        return rank(a) < rank(b);
    });
    return keys;
}

} // namespace musb::doc
