// Fuzzes the nav2 map loader (SPEC §12): a map.yaml and its image, both from the input, give a
// map or an error naming the file, never a crash. Input: the yaml, a line "%%IMAGE%%", the image
// bytes (written as map.pgm beside the yaml; the yaml's "image" decides what is read).

#include "fuzzsupport.h"

#include "document/navmap.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

using namespace musb;

namespace {

void write(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    fuzz::require(file.open(QIODevice::WriteOnly | QIODevice::Truncate), "the scratch file opens");
    file.write(bytes);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const QTemporaryDir scratch;
    fuzz::require(scratch.isValid(), "a scratch folder");
    const QByteArray input = fuzz::bytesOf(data, size);
    static const QByteArray separator("\n%%IMAGE%%\n");
    const qsizetype at = input.indexOf(separator);
    const QString yamlPath = scratch.filePath(QStringLiteral("map.yaml"));
    write(yamlPath, at < 0 ? input : input.left(at));
    write(scratch.filePath(QStringLiteral("map.pgm")), at < 0 ? QByteArray() : input.mid(at + separator.size()));

    const doc::NavMapResult result = doc::loadNavMap(yamlPath);
    if (!result.map) {
        fuzz::require(!result.error.isEmpty(), "a refused map says why");
        return 0;
    }
    const doc::NavMap &map = *result.map;
    fuzz::require(!map.image.isNull() && map.image.format() == QImage::Format_Grayscale8, "a loaded map has its image");
    fuzz::require(map.resolution > 0, "a loaded map has a positive resolution");
    (void)map.worldBounds();
    return 0;
}
