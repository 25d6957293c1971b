#pragma once
// A thin widget around doc::TimePlot: paints it at the widget's size, and a click or drag in the
// plot asks for that time (the caller scrubs the preview to it).

#include "rendering/timeplot.h"

#include <QWidget>

namespace musb::ui {

/// Shows one TimePlot; emits timeRequested while the user clicks or drags over it.
class TimePlotWidget final : public QWidget
{
    Q_OBJECT
public:
    explicit TimePlotWidget(QWidget *parent = nullptr);

    const doc::TimePlot &plot() const { return m_plot; }
    /// Replaces the plot, keeping the cursor.
    void setPlot(doc::TimePlot plot);
    void setCursor(Seconds t);

    QSize sizeHint() const override { return {640, 300}; }
    QSize minimumSizeHint() const override { return {320, 180}; }

signals:
    void timeRequested(musb::Seconds t);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    doc::TimePlot m_plot;
};

} // namespace musb::ui
