#pragma once
// A nav2 occupancy map (map.yaml + PGM/PNG) to trace the floor over, in the robot's map frame (SPEC §12).

#include <QByteArray>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QTransform>

#include <optional>

namespace musb::doc {

/// The map as drawn: occupied black, free white, unknown grey, placed by resolution, origin and yaw.
struct NavMap final
{
    QImage image;            ///< Grayscale8, row 0 at the top as in the file
    QString imagePath;       ///< absolute (a stored copy's: as its yaml names it)
    double resolution = 0.05;///< metres per pixel
    QPointF origin;          ///< map-frame position of the lower-left pixel's lower-left corner
    double yaw = 0;          ///< radians
    bool negate = false;
    double occupiedThresh = 0.65;
    double freeThresh = 0.196;
    QString mode = QStringLiteral("trinary");

    /// Image coordinates (u right, v down, in pixels) to the map frame (x right, y up):
    /// pixel column c, row r covers x = origin_x + c·res, y = origin_y + (height − 1 − r)·res.
    QTransform pixelToWorld() const;
    QRectF worldBounds() const;
};

/// A loaded map or the reason it could not be loaded (for the user to act on).
struct NavMapResult final
{
    std::optional<NavMap> map;
    QString error;
};

/// Reads a map.yaml (the flat subset nav2 writes) and its image, relative to the yaml.
NavMapResult loadNavMap(const QString &yamlPath);
/// The same from the bytes of a stored copy (the yaml and the image it names); yamlName names
/// the map in messages.
NavMapResult loadNavMap(const QByteArray &yaml, const QByteArray &image, const QString &yamlName);

} // namespace musb::doc
