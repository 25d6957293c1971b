#pragma once
// What the preview's heatmap shows: the search reward (Fig. 1), one resident's likelihood or one
// of its four components (Fig. 3), or where available queried residents are expected.

#include "previewsnapshot.h"

#include <QColor>
#include <QHash>
#include <QString>

#include <vector>

namespace musb::ui {

enum class HeatMode {
    Reward,       ///< r(R,t)/A(R), the reward of Eq. 17 before δ, per m² (as PlanRenderer::heat)
    Combined,     ///< L(p,R,t), Eq. 12
    Schedule,     ///< L_s, Eq. 3
    LastKnown,    ///< L_lkr, Eq. 4
    Learned,      ///< L_l, Eq. 5–6
    Environment,  ///< L_env, Eq. 7–9
    Availability, ///< Σ_p β_p(t)·L(p,R,t) over the queried residents
};

/// One evaluation of the heatmap: a value per region of the snapshot's floor.
struct HeatValues final
{
    std::vector<Real> values; ///< by region index of the snapshot's floor; empty: nothing to show
    Real max = 0;
    QString title;            ///< e.g. "search reward"
    QString unit;             ///< e.g. "r(R,t) / A(R), per m²"
    HeatMode mode = HeatMode::Reward;
};

/// Evaluates a HeatMode on a snapshot; pure functions so that tests and exports can use them.
class Heatmap final
{
public:
    /// The mode in words, for menus and legends.
    static QString modeName(HeatMode mode);
    /// One sentence on what the mode shows, with the paper's symbol (for tooltips).
    static QString modeDetail(HeatMode mode);
    /// Whether the mode is about one resident (the likelihoods).
    static bool needsResident(HeatMode mode);
    /// resident: index into the snapshot's home residents (likelihood modes; -1: the first queried).
    static HeatValues evaluate(const PreviewSnapshot &snapshot, HeatMode mode, int resident, Seconds t);
    /// Region id → heat colour (white → red, PlanRenderer::heatColour), for FloorScene's overlay.
    static QHash<QString, QColor> fills(const PreviewSnapshot &snapshot, const HeatValues &heat);
};

} // namespace musb::ui
