#include "rendering/pngimage.h"

#include <QImage>
#include <QPainter>

#include <cmath>

namespace musb::doc {

bool writePngImage(QSize size, const std::function<void(QPainter &, const QRectF &)> &paint,
                   const QString &path, QString *error)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter p(&image);
        paint(p, QRectF(QPointF(0, 0), QSizeF(size)));
    }
    if (image.save(path, "PNG"))
        return true;
    if (error)
        *error = QStringLiteral("cannot write the PNG image");
    return false;
}

QSize pixelSize(QSizeF scene)
{
    return {int(std::ceil(scene.width())), int(std::ceil(scene.height()))};
}

} // namespace musb::doc
