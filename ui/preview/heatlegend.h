#pragma once
// The heatmap's legend as a strip under the floor canvas (never over the floor): what is shown
// and when, its colour scale with values, the path's symbols, a note, and the scale bar.

#include "heatmap.h"

#include <QWidget>

#include <vector>

namespace musb::ui {

/// The on-screen twin of PlanRenderer's legend, laid out in one row beside the canvas's edge.
class HeatLegend final : public QWidget
{
    Q_OBJECT
public:
    explicit HeatLegend(QWidget *parent = nullptr);

    void setHeat(const HeatValues &heat);
    void setTime(Seconds t);
    void setPathShown(bool shown);
    /// Whether the live robot's plan (a replanned path, drawn over the preview's) is on the floor.
    void setRobotPathShown(bool shown);
    bool isRobotPathShown() const { return m_robotPath; }
    /// The texts of the path's entries shown now, top to bottom.
    QStringList pathEntries() const;
    /// A line under the title: "planning…", "no plan: …" (empty: none).
    void setNote(const QString &note);
    /// Whether the heatmap part is shown (the scale bar always is).
    void setHeatShown(bool shown);
    /// The canvas's zoom, for the scale bar.
    void setPixelsPerMetre(double ppm);
    const QString &title() const { return m_heat.title; }
    const QString &note() const { return m_note; }
    /// A value under the colour scale's bar: its text and where it is drawn (pixels).
    struct TickLabel
    {
        QString text;
        int left = 0;
        int width = 0;
    };
    /// The values under a bar of five ticks from 0 to max (max < 0: no values, dashes): all five
    /// where they fit side by side with a space between, else every other one, else the ends.
    static std::vector<TickLabel> tickLabels(double max, const QRect &bar, const QFontMetrics &fm);
    /// For a map with one value in every region ("0 0 0 0 0" on a scale would say nothing), the
    /// words the legend shows instead of the scale; empty when the values differ.
    static QString flatText(const HeatValues &heat);
    QSize sizeHint() const override;
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    /// Whether, this wide, the path's entries go under the colour scale rather than beside it.
    bool pathBelow(int width) const;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct PathEntry
    {
        QString text;
        enum class Symbol { Path, Badge, Robot, RobotPlan } symbol;
    };
    std::vector<PathEntry> pathSymbols() const;
    void paintScale(QPainter &p, const QRect &box) const;

    HeatValues m_heat;
    Seconds m_time = 0;
    bool m_path = false;
    bool m_robotPath = false;
    bool m_heatShown = true;
    double m_ppm = 20;
    QString m_note;
};

} // namespace musb::ui
