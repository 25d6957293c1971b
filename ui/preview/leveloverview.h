#pragma once
// Every level of a building at once: small multiples of the preview at the scrubbed time.

#include "previewsnapshot.h"

#include <QWidget>

#include <vector>

namespace musb::ui {

class PreviewController;
class PreviewOverlay;

/// The levels side by side (doc::PlanRenderer, as the exports), each with its heatmap and its
/// part of the path, and per level the chance that the residents sought are there at the
/// scrubbed time. A click on a level shows it on the canvas.
class LevelOverview final : public QWidget
{
    Q_OBJECT
public:
    LevelOverview(PreviewController *controller, PreviewOverlay *overlay, QWidget *parent = nullptr);

    /// Per level, Σ over its regions of L(p, R, t) (Eq. 12) averaged over the residents sought:
    /// the chance that one sought resident is on that level at t (empty without a plan).
    static std::vector<double> soughtChance(const PreviewSnapshot &snapshot, Seconds t);
    const std::vector<double> &chances() const { return m_chances; }
    QSize sizeHint() const override;

signals:
    void levelRequested(int level);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void refresh();

    PreviewController *m_controller;
    PreviewOverlay *m_overlay;
    std::vector<double> m_chances;
    long long m_step = -1;
};

} // namespace musb::ui
