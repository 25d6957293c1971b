#include "previewexport.h"

#include <QFileInfo>
#include <QObject>
#include <QPainter>
#include <QPrinter>

namespace musb::ui {

void PreviewExport::setUp(doc::PlanRenderer &renderer, const PreviewSnapshot &s, Seconds t, const HeatValues *heat)
{
    renderer.setHome(s.pre->home(), s.pre->floor());
    renderer.setPlan(s.plan.get());
    renderer.setTime(t);
    // What is on screen: the reward is the renderer's own; any other mode is handed over.
    if (heat && heat->mode != HeatMode::Reward && !heat->values.empty())
        renderer.setHeatLayer({heat->values, heat->title, heat->unit});
}

bool PreviewExport::write(const PreviewSnapshot &s, Seconds t, const QString &path, doc::ImageFormat format,
                          QString *error, const HeatValues *heat)
{
    if (!s.pre || !s.plan) {
        if (error)
            *error = QObject::tr("there is no plan to export yet");
        return false;
    }
    doc::PlanRenderer renderer;
    setUp(renderer, s, t, heat);
    return doc::writePlanImage(renderer, path, format, error);
}

doc::ImageFormat PreviewExport::formatOf(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("svg"))
        return doc::ImageFormat::Svg;
    if (suffix == QLatin1String("pdf"))
        return doc::ImageFormat::Pdf;
    return doc::ImageFormat::Png;
}

bool PreviewExport::print(const PreviewSnapshot &s, Seconds t, QPrinter &printer, const HeatValues *heat)
{
    if (!s.pre || !s.plan)
        return false;
    doc::PlanRenderer renderer;
    setUp(renderer, s, t, heat);
    QPainter p;
    if (!p.begin(&printer))
        return false;
    renderer.paint(p, printer.pageRect(QPrinter::DevicePixel).translated(-printer.pageRect(QPrinter::DevicePixel).topLeft()));
    return p.end();
}

} // namespace musb::ui
