#pragma once
// One way to paint a scene into a PNG file, for every renderer of the document layer.

#include <QRectF>
#include <QSize>
#include <QString>

#include <functional>

class QPainter;

namespace musb::doc {

/// Paints paint(painter, {0, 0, size}) on white into a size-pixel image and saves it as PNG;
/// false and *error ("cannot write the PNG image") when the file cannot be written.
bool writePngImage(QSize size, const std::function<void(QPainter &, const QRectF &)> &paint,
                   const QString &path, QString *error = nullptr);

/// The pixel size that holds a scene of this size (rounded up).
QSize pixelSize(QSizeF scene);

} // namespace musb::doc
