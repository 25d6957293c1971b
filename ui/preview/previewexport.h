#pragma once
// Exports and prints the shown preview with doc::PlanRenderer (the same drawing as
// `musb plan --png/--svg/--pdf`), at the scrubbed time.

#include "heatmap.h"
#include "previewsnapshot.h"

#include "rendering/planrenderer.h"

#include <QString>

class QPrinter;
class QWidget;

namespace musb::ui {

/// The studio's side of PlanRenderer: image files, printing, and the file dialog around them.
class PreviewExport final
{
public:
    /// A renderer of the snapshot at time t coloured by heat, the heatmap on screen (null or
    /// empty: the search reward); it points into the snapshot, which must outlive it.
    static void setUp(doc::PlanRenderer &renderer, const PreviewSnapshot &snapshot, Seconds t,
                      const HeatValues *heat = nullptr);
    /// PNG, SVG or PDF by format; false and *error on failure or without a plan.
    static bool write(const PreviewSnapshot &snapshot, Seconds t, const QString &path, doc::ImageFormat format,
                      QString *error = nullptr, const HeatValues *heat = nullptr);
    /// The format a file name asks for (by suffix), PNG if unknown.
    static doc::ImageFormat formatOf(const QString &path);
    /// Paints onto a printer's page (aspect kept).
    static bool print(const PreviewSnapshot &snapshot, Seconds t, QPrinter &printer, const HeatValues *heat = nullptr);
};

} // namespace musb::ui
