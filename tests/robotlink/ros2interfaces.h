#pragma once
// The ROS 2 interface definitions kept in tests/data/ros2-interfaces (see SOURCES.md there), read
// as rosidl reads .msg and .action files, and a check of a JSON value against one of them the way
// rosbridge's message_conversion would take it: every member a field of the type, every value of
// the field's JSON type (integers for integer fields, in range), fixed-size arrays of their size.

#include <QDir>
#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <limits>

namespace musb::test {

/// One field of a message: its type (resolved to "pkg/Name" or a primitive), array shape, name.
struct Ros2Field
{
    QString type;
    QString name;
    bool array = false;
    int fixedSize = -1; ///< T[N]
    int maxSize = -1;   ///< T[<=N]
};

class Ros2Interfaces
{
public:
    /// root: tests/data/ros2-interfaces; release picks nav2_msgs' folder (humble, jazzy, kilted).
    Ros2Interfaces(const QString &root, const QString &nav2Release)
        : m_root(root)
        , m_release(nav2Release)
    {
    }

    /// The fields of "pkg/Name" (or "pkg/msg/Name"); for an action "pkg/action/Name#goal",
    /// "#result" or "#feedback". Empty with *error set if no definition is kept for it.
    QList<Ros2Field> fields(const QString &type, QString *error = nullptr)
    {
        const QString key = canonical(type);
        if (auto it = m_cache.find(key); it != m_cache.end())
            return *it;
        const QStringList parts = key.split(u'#');
        const QStringList name = parts.at(0).split(u'/');
        // "pkg/srv/Name#request" or "#response": a service; nav2's services are kept once.
        const bool service = name.size() == 3 && name.at(1) == u"srv";
        const bool action = parts.size() == 2 && !service;
        const QString pkg = name.value(0), base = name.value(name.size() - 1);
        const QString dir = pkg == QLatin1String("nav2_msgs") && !service ? pkg + u'/' + m_release : pkg;
        const QString kind = service ? QStringLiteral("srv") : action ? QStringLiteral("action") : QStringLiteral("msg");
        QFile f(m_root + u'/' + dir + u'/' + kind + u'/' + base + u'.' + kind);
        if (!f.open(QIODevice::ReadOnly)) {
            if (error)
                *error = QStringLiteral("no definition of %1 kept (%2)").arg(type, f.fileName());
            return {};
        }
        QStringList sections = QString::fromUtf8(f.readAll()).split(QRegularExpression(QStringLiteral("^---\\s*$"),
                                                                                        QRegularExpression::MultilineOption));
        int index = 0;
        if (action)
            index = parts.at(1) == u"goal" ? 0 : parts.at(1) == u"result" ? 1 : 2;
        else if (service)
            index = parts.value(1) == u"response" ? 1 : 0;
        const QList<Ros2Field> list = parse(sections.value(index), pkg);
        m_cache.insert(key, list);
        return list;
    }

    /// Every way value breaks type, one line each with the member's path; empty if it conforms.
    QStringList check(const QJsonValue &value, const QString &type, const QString &path = QStringLiteral("msg"))
    {
        QStringList faults;
        checkMessage(value, type, path, faults);
        return faults;
    }

    static bool isPrimitive(const QString &t)
    {
        static const QStringList p = {"bool", "byte", "char", "octet", "int8", "uint8", "int16", "uint16", "int32",
                                      "uint32", "int64", "uint64", "float32", "float64", "string", "wstring"};
        return p.contains(t);
    }

private:
    static QString canonical(QString type)
    {
        // "pkg/msg/Name" → "pkg/Name"; actions keep their marker.
        type.replace(QStringLiteral("/msg/"), QStringLiteral("/"));
        return type;
    }

    QList<Ros2Field> parse(const QString &text, const QString &pkg) const
    {
        QList<Ros2Field> list;
        static const QRegularExpression field(QStringLiteral(R"(^\s*([A-Za-z0-9_/]+)(<=\d+)?(\[(<=)?(\d*)\])?\s+([a-z][a-z0-9_]*)\s*(.*)$)"));
        for (QString line : text.split(u'\n')) {
            line = line.section(u'#', 0, 0).trimmed();
            if (line.isEmpty())
                continue;
            const QRegularExpressionMatch m = field.match(line);
            if (!m.hasMatch())
                continue; // constants (NAME=value) do not match the lower-case field name
            if (m.captured(7).startsWith(u'='))
                continue;
            Ros2Field f;
            f.type = m.captured(1);
            f.name = m.captured(6);
            f.array = !m.captured(3).isEmpty();
            if (f.array && !m.captured(5).isEmpty())
                (m.captured(4).isEmpty() ? f.fixedSize : f.maxSize) = m.captured(5).toInt();
            if (!isPrimitive(f.type) && !f.type.contains(u'/'))
                f.type = (f.type == u"Header" ? QStringLiteral("std_msgs") : pkg) + u'/' + f.type;
            list.append(f);
        }
        return list;
    }

    void checkMessage(const QJsonValue &value, const QString &type, const QString &path, QStringList &faults)
    {
        if (!value.isObject()) {
            faults << QStringLiteral("%1 must be an object (%2)").arg(path, type);
            return;
        }
        QString error;
        const QList<Ros2Field> list = fields(type, &error);
        if (list.isEmpty() && !error.isEmpty()) {
            faults << QStringLiteral("%1: %2").arg(path, error);
            return;
        }
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            const auto f = std::find_if(list.begin(), list.end(), [&](const Ros2Field &x) { return x.name == it.key(); });
            if (f == list.end()) {
                faults << QStringLiteral("%1.%2 is not a field of %3").arg(path, it.key(), type);
                continue;
            }
            checkField(it.value(), *f, path + u'.' + it.key(), faults);
        }
    }

    void checkField(const QJsonValue &v, const Ros2Field &f, const QString &path, QStringList &faults)
    {
        if (f.array && f.type != u"uint8" && f.type != u"byte") {
            if (!v.isArray()) {
                faults << QStringLiteral("%1 must be a list (%2[])").arg(path, f.type);
                return;
            }
            const QJsonArray a = v.toArray();
            if (f.fixedSize >= 0 && a.size() != f.fixedSize)
                faults << QStringLiteral("%1 must have %2 elements, not %3").arg(path).arg(f.fixedSize).arg(a.size());
            if (f.maxSize >= 0 && a.size() > f.maxSize)
                faults << QStringLiteral("%1 may have at most %2 elements").arg(path).arg(f.maxSize);
            for (qsizetype i = 0; i < a.size(); ++i)
                checkScalar(a.at(i), f.type, QStringLiteral("%1[%2]").arg(path).arg(i), faults);
            return;
        }
        if (f.array) {
            // uint8[] and byte[]: rosbridge sends a base64 string and takes that or a list of bytes.
            if (v.isString()) {
                if (QByteArray::fromBase64Encoding(v.toString().toLatin1(), QByteArray::AbortOnBase64DecodingErrors).decodingStatus
                    != QByteArray::Base64DecodingStatus::Ok)
                    faults << QStringLiteral("%1 is not base64 (%2[])").arg(path, f.type);
            } else if (v.isArray()) {
                const QJsonArray a = v.toArray();
                for (qsizetype i = 0; i < a.size(); ++i)
                    checkScalar(a.at(i), f.type, QStringLiteral("%1[%2]").arg(path).arg(i), faults);
            } else {
                faults << QStringLiteral("%1 must be a base64 string or a list of bytes (%2[])").arg(path, f.type);
            }
            return;
        }
        checkScalar(v, f.type, path, faults);
    }

    void checkScalar(const QJsonValue &v, const QString &type, const QString &path, QStringList &faults)
    {
        if (!isPrimitive(type)) {
            checkMessage(v, type, path, faults);
            return;
        }
        if (type == u"bool") {
            if (!v.isBool())
                faults << QStringLiteral("%1 must be a boolean").arg(path);
        } else if (type == u"string" || type == u"wstring") {
            if (!v.isString())
                faults << QStringLiteral("%1 must be a string").arg(path);
        } else if (type.startsWith(u"float")) {
            if (!v.isDouble() || !std::isfinite(v.toDouble()))
                faults << QStringLiteral("%1 must be a finite number (%2)").arg(path, type);
        } else {
            const double d = v.toDouble(std::numeric_limits<double>::quiet_NaN());
            const bool integral = v.isDouble() && std::isfinite(d) && std::floor(d) == d;
            const bool isUnsigned = type.startsWith(u'u') || type == u"byte" || type == u"octet" || type == u"char";
            const int bits = type.endsWith(u"64") ? 64 : type.endsWith(u"32") ? 32 : type.endsWith(u"16") ? 16 : 8;
            const double high = isUnsigned ? std::ldexp(1.0, bits) - 1 : std::ldexp(1.0, bits - 1) - 1;
            const double low = isUnsigned ? 0 : -std::ldexp(1.0, bits - 1);
            if (!integral)
                faults << QStringLiteral("%1 must be a JSON integer (%2), not %3").arg(path, type, v.isDouble() ? QString::number(d, 'g', 17) : QStringLiteral("that"));
            else if (d < low || d > high)
                faults << QStringLiteral("%1 = %2 is out of range for %3").arg(path).arg(d, 0, 'g', 17).arg(type);
        }
    }

    QString m_root;
    QString m_release;
    QHash<QString, QList<Ros2Field>> m_cache;
};

/// Whether a number in a frame's text is written as an integer ("1", not "1.0" or "1e9"): a
/// parsed QJsonValue cannot tell, rosbridge's json.loads can. Every "sec"/"nanosec" member of the
/// frame is checked this way.
inline QStringList nonIntegerStamps(const QByteArray &frame)
{
    QStringList faults;
    static const QRegularExpression stamp(QStringLiteral(R"re("(sec|nanosec)"\s*:\s*([-0-9.eE+]+))re"));
    auto it = stamp.globalMatch(QString::fromUtf8(frame));
    while (it.hasNext()) {
        const QRegularExpressionMatch m = it.next();
        static const QRegularExpression integer(QStringLiteral("^-?[0-9]+$"));
        if (!integer.match(m.captured(2)).hasMatch())
            faults << QStringLiteral("\"%1\": %2 is not written as a JSON integer").arg(m.captured(1), m.captured(2));
    }
    return faults;
}

} // namespace musb::test
