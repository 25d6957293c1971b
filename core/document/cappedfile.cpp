#include "cappedfile.h"

#include <QFile>

namespace musb::doc {

std::optional<QByteArray> readCapped(const QString &path, qint64 maxBytes, ReadFailure *failure)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *failure = {false, file.errorString()};
        return std::nullopt;
    }
    if (file.size() > maxBytes) {
        *failure = {true, {}};
        return std::nullopt;
    }
    return file.readAll();
}

} // namespace musb::doc
