#pragma once
// What the preview shows: one planned query over one state of the home, immutable and shared
// between the planning thread, the canvas, the plots, the simulation and the robot panel.

#include "model/home.h"
#include "model/issue.h"
#include "planning/planner.h"
#include "planning/searchplanner.h"

#include <QMetaType>
#include <QtGlobal>

#include <memory>

namespace musb::ui {

/// One result of the background planner: the input it was made from and the plan (or why none).
struct PreviewSnapshot final
{
    /// Increases with every input change; a snapshot older than the newest shown is dropped.
    quint64 generation = 0;
    /// The home and date the plan was made for (floor, schedules, L_s, L_l, L_env).
    std::shared_ptr<const Precomputation> pre;
    /// The query as planned (residents in order, start, deadline, from, date, detections).
    Query query;
    /// The planner that made it (SPEC §13: musb-belief unless the user chose musb).
    PlannerId planner = PlannerId::MusbBelief;
    /// Null when planning failed; issues then say why.
    std::shared_ptr<const Plan> plan;
    Issues issues;
    /// Wall time from the input change to this snapshot, and of the plan alone (ms).
    double latencyMs = 0;
    double planMs = 0;

    bool hasPlan() const { return plan != nullptr; }
};

using SnapshotPtr = std::shared_ptr<const PreviewSnapshot>;

} // namespace musb::ui

Q_DECLARE_METATYPE(musb::ui::SnapshotPtr)
