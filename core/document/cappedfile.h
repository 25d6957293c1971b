#pragma once
// Reading a whole file the user named, with a ceiling on its size: one reader for every such file.

#include <QByteArray>
#include <QString>

#include <optional>

namespace musb::doc {

/// Why readCapped() gave no bytes.
struct ReadFailure final
{
    bool tooLarge = false; ///< the file is larger than the ceiling
    QString reason;        ///< else why it cannot be read, in Qt's words
};

/// The file's bytes, or nullopt with *failure set when it cannot be opened or is larger than
/// maxBytes (then nothing of it is read).
std::optional<QByteArray> readCapped(const QString &path, qint64 maxBytes, ReadFailure *failure);

} // namespace musb::doc
