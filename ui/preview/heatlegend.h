#pragma once
// The heatmap's legend floating over the canvas: what is shown, its scale with values, the
// path's symbols and the time.

#include "heatmap.h"

#include <QWidget>

namespace musb::ui {

/// A small painted key in a corner of the floor view (the on-screen twin of PlanRenderer's legend).
class HeatLegend final : public QWidget
{
    Q_OBJECT
public:
    explicit HeatLegend(QWidget *parent = nullptr);

    void setHeat(const HeatValues &heat);
    void setTime(Seconds t);
    void setPathShown(bool shown);
    /// A line under the scale: "planning…", "no plan: …" (empty: none).
    void setNote(const QString &note);
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    HeatValues m_heat;
    Seconds m_time = 0;
    bool m_path = false;
    QString m_note;
};

} // namespace musb::ui
