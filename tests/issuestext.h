#pragma once
// What a failing test prints about a home's issues: every issue as "feature: message", a line each.

#include "model/issue.h"

#include <QString>
#include <QStringList>

namespace musb::test {

inline QString describe(const Issues &issues)
{
    QStringList lines;
    for (const Issue &i : issues)
        lines << QString::fromStdString(i.feature + ": " + i.message);
    return lines.join(u'\n');
}

} // namespace musb::test
