#pragma once
// The broken home files of tests/data/homefile/broken-variants.txt: each a test home with a few
// members spoiled, for the reader's faults.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

namespace musb::test {

struct BrokenHome final
{
    QString name;
    QByteArray json;
};

namespace broken {

inline QJsonValue parsed(const QString &value)
{
    return QJsonDocument::fromJson("[" + value.toUtf8() + "]").array().at(0); // scalars too
}

/// node with the member at keys set to value (JSON), appended to ("-"), or removed ("DELETE").
inline QJsonValue patched(const QJsonValue &node, QStringList keys, const QString &value)
{
    const QString key = keys.takeFirst();
    if (node.isArray()) {
        QJsonArray a = node.toArray();
        if (!keys.isEmpty())
            a[key.toInt()] = patched(a.at(key.toInt()), keys, value);
        else if (key == u'-')
            a.append(parsed(value));
        else if (value == QLatin1String("DELETE"))
            a.removeAt(key.toInt());
        else
            a[key.toInt()] = parsed(value);
        return a;
    }
    QJsonObject o = node.toObject();
    if (!keys.isEmpty())
        o[key] = patched(o.value(key), keys, value);
    else if (value == QLatin1String("DELETE"))
        o.remove(key);
    else
        o[key] = parsed(value);
    return o;
}

inline QByteArray readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("test bug: cannot read %s", qPrintable(path));
    return f.readAll();
}

} // namespace broken

/// Every variant of `dataDir`/broken-variants.txt (dataDir: tests/data/homefile), in its order.
inline QList<BrokenHome> brokenHomes(const QString &dataDir)
{
    QList<BrokenHome> homes;
    QList<QJsonValue> docs;
    const QString table = QString::fromUtf8(broken::readAll(dataDir + QStringLiteral("/broken-variants.txt")));
    for (const QString &line : table.split(u'\n')) {
        if (line.trimmed().isEmpty() || line.startsWith(u'#'))
            continue;
        const QStringList parts = line.split(u' ');
        if (parts.size() < 4)
            qFatal("test bug: broken-variants.txt: %s", qPrintable(line));
        const QString name = parts[0], base = parts[1], pointer = parts[2];
        const QString value = parts.mid(3).join(u' ');
        if (homes.isEmpty() || homes.back().name != name) {
            homes.push_back({name, {}});
            docs.push_back(base == QLatin1String("raw")
                               ? QJsonValue()
                               : QJsonDocument::fromJson(broken::readAll(dataDir + u'/' + base + QStringLiteral(".json")))
                                     .object());
        }
        if (base == QLatin1String("raw"))
            homes.back().json = broken::parsed(value).toString().toUtf8();
        else
            docs.back() = broken::patched(docs.back(), pointer.split(u'/', Qt::SkipEmptyParts), value);
    }
    for (qsizetype i = 0; i < homes.size(); ++i)
        if (docs[i].isObject())
            homes[i].json = QJsonDocument(docs[i].toObject()).toJson();
    return homes;
}

} // namespace musb::test
