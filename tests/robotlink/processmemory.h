#pragma once
// What the link's memory tests measure: this process's resident set (the robot link's flood tests
// and the robot panel's).

#include <QByteArray>
#include <QFile>

namespace musb::test {

/// VmRSS of this process in KiB, 0 where /proc cannot say.
inline qint64 residentKiB()
{
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').value(0).toLongLong();
    return 0;
}

} // namespace musb::test
