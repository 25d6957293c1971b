// RobotPanel::setPreview, kept apart from robotpanel.cpp so that the panel links without the
// preview's controller (the panel's tests feed it snapshots of their own).

#include "robotpanel.h"

#include "preview/previewcontroller.h"

namespace musb::ui {

void RobotPanel::setPreview(PreviewController *preview)
{
    // The snapshot shown is what the user looked at: its query and its Precomputation go out.
    setSnapshotSource([preview] { return preview ? preview->current() : SnapshotPtr(); });
    if (preview)
        connect(preview, &PreviewController::snapshotChanged, this, &RobotPanel::refreshQuery);
}

} // namespace musb::ui
