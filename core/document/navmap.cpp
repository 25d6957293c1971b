#include "navmap.h"

#include "cappedfile.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QImageReader>
#include <QRegularExpression>

#include <cmath>

namespace musb::doc {

namespace {

constexpr qint64 kMaxMapPixels = 64 * 1024 * 1024; ///< 64 megapixels: 400 m × 400 m at 5 cm
constexpr qint64 kMaxYamlBytes = 1 << 20;

// lupdate files the tr("…") calls here under the enclosing namespace's context: look them up there.
QString tr(const char *text)
{
    return QCoreApplication::translate("musb::doc", text);
}

QString unquote(QString value)
{
    value = value.trimmed();
    if (value.size() >= 2 && (value.front() == QLatin1Char('"') || value.front() == QLatin1Char('\''))
        && value.back() == value.front())
        return value.mid(1, value.size() - 2);
    return value;
}

/// "key: value" lines; comments and blank lines skipped. nav2's map.yaml needs no more of YAML.
QHash<QString, QString> readFlatYaml(const QByteArray &bytes)
{
    QHash<QString, QString> values;
    for (const QByteArray &raw : bytes.split('\n')) {
        QString line = QString::fromUtf8(raw);
        const int hash = line.indexOf(QLatin1Char('#'));
        if (hash >= 0 && line.left(hash).count(QLatin1Char('"')) % 2 == 0)
            line = line.left(hash);
        const int colon = line.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            continue;
        values.insert(line.left(colon).trimmed(), unquote(line.mid(colon + 1)));
    }
    return values;
}

std::optional<double> number(const QString &text)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

/// The pixel as nav2 reads it: occupancy probability p, then trinary/scale/raw to a grey level.
uchar drawnGrey(int value, const NavMap &m)
{
    if (m.mode == QLatin1String("raw"))
        return static_cast<uchar>(value);
    const double p = m.negate ? value / 255.0 : (255 - value) / 255.0;
    if (p > m.occupiedThresh)
        return 0;
    if (p < m.freeThresh)
        return 254;
    if (m.mode == QLatin1String("scale"))
        return static_cast<uchar>(std::lround(254 * (1 - (p - m.freeThresh) / (m.occupiedThresh - m.freeThresh))));
    return 205;
}

} // namespace

QTransform NavMap::pixelToWorld() const
{
    const double c = std::cos(yaw) * resolution;
    const double s = std::sin(yaw) * resolution;
    const double h = image.height();
    return QTransform(c, s, s, -c, origin.x() - h * s, origin.y() + h * c);
}

QRectF NavMap::worldBounds() const
{
    return pixelToWorld().mapRect(QRectF(0, 0, image.width(), image.height()));
}

namespace {

/// Parses the yaml's bytes; the image is read from imageBytes when given, else from its file.
NavMapResult parseNavMap(const QByteArray &bytes, const QString &yamlPath, const QByteArray *imageBytes)
{
    const QHash<QString, QString> yaml = readFlatYaml(bytes);
    NavMap map;
    const QString image = yaml.value(QStringLiteral("image"));
    if (image.isEmpty())
        return {std::nullopt, tr("%1: no \"image\"").arg(yamlPath)};
    // A stored copy's image is named as its yaml names it: no file of that path is read.
    map.imagePath = QFileInfo(image).isAbsolute() || imageBytes
                        ? image
                        : QFileInfo(yamlPath).absoluteDir().absoluteFilePath(image);
    const auto res = number(yaml.value(QStringLiteral("resolution")));
    if (!res || *res <= 0)
        return {std::nullopt, tr("%1: \"resolution\" must be a positive number").arg(yamlPath)};
    map.resolution = *res;
    static const QRegularExpression sep(QStringLiteral("[\\[\\],\\s]+"));
    const QStringList origin = yaml.value(QStringLiteral("origin")).split(sep, Qt::SkipEmptyParts);
    const auto ox = origin.size() == 3 ? number(origin[0]) : std::nullopt;
    const auto oy = origin.size() == 3 ? number(origin[1]) : std::nullopt;
    const auto oyaw = origin.size() == 3 ? number(origin[2]) : std::nullopt;
    if (!ox || !oy || !oyaw)
        return {std::nullopt, tr("%1: \"origin\" must be [x, y, yaw]").arg(yamlPath)};
    map.origin = QPointF(*ox, *oy);
    map.yaw = *oyaw;
    map.negate = number(yaml.value(QStringLiteral("negate"), QStringLiteral("0"))).value_or(0) != 0;
    map.occupiedThresh = number(yaml.value(QStringLiteral("occupied_thresh"))).value_or(0.65);
    map.freeThresh = number(yaml.value(QStringLiteral("free_thresh"))).value_or(0.196);
    map.mode = yaml.value(QStringLiteral("mode"), QStringLiteral("trinary"));
    if (!(map.freeThresh >= 0 && map.freeThresh < map.occupiedThresh && map.occupiedThresh <= 1))
        return {std::nullopt, tr("%1: \"free_thresh\" and \"occupied_thresh\" must satisfy 0 ≤ free < occupied ≤ 1")
                                  .arg(yamlPath)};

    QBuffer buffer;
    QImageReader reader;
    if (imageBytes) {
        buffer.setData(*imageBytes);
        buffer.open(QIODevice::ReadOnly);
        reader.setDevice(&buffer);
    } else {
        reader.setFileName(map.imagePath);
    }
    const QSize size = reader.size();
    if (size.isValid() && qint64(size.width()) * size.height() > kMaxMapPixels)
        return {std::nullopt, tr("%1: the image %2 has %3 × %4 pixels; maps over 64 megapixels are refused")
                                  .arg(yamlPath, map.imagePath).arg(size.width()).arg(size.height())};
    QImage raw = reader.read();
    if (raw.isNull())
        return {std::nullopt, tr("%1: the image %2 cannot be read: %3")
                                  .arg(yamlPath, map.imagePath, reader.errorString())};
    raw = raw.convertToFormat(QImage::Format_Grayscale8);
    map.image = QImage(raw.size(), QImage::Format_Grayscale8);
    if (raw.isNull() || map.image.isNull())
        return {std::nullopt, tr("%1: the image %2 does not fit in memory").arg(yamlPath, map.imagePath)};
    for (int y = 0; y < raw.height(); ++y) {
        const uchar *in = raw.constScanLine(y);
        uchar *out = map.image.scanLine(y);
        for (int x = 0; x < raw.width(); ++x)
            out[x] = drawnGrey(in[x], map);
    }
    return {std::move(map), {}};
}

} // namespace

NavMapResult loadNavMap(const QString &yamlPath)
{
    ReadFailure failure;
    const std::optional<QByteArray> yaml = readCapped(yamlPath, kMaxYamlBytes, &failure);
    if (!yaml)
        return {std::nullopt, failure.tooLarge ? tr("%1: the yaml is over 1 MiB; a nav2 map.yaml has a few lines").arg(yamlPath)
                                               : tr("%1: cannot be read: %2").arg(yamlPath, failure.reason)};
    return parseNavMap(*yaml, yamlPath, nullptr);
}

NavMapResult loadNavMap(const QByteArray &yaml, const QByteArray &image, const QString &yamlName)
{
    if (yaml.size() > kMaxYamlBytes)
        return {std::nullopt, tr("%1: the yaml is over 1 MiB; a nav2 map.yaml has a few lines").arg(yamlName)};
    return parseNavMap(yaml, yamlName, &image);
}

} // namespace musb::doc
