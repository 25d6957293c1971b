#pragma once
// The paper's Fig. 5 in a widget: doc::ExperimentChart scaled into the widget's rectangle.

#include "simulation/daysexperiment.h"
#include "simulation/experiment.h"

#include <QWidget>

#include <memory>

namespace musb::ui {

/// Shows the success-rate chart of one experiment (or a hint before the first).
class ExperimentChartWidget final : public QWidget
{
    Q_OBJECT
public:
    explicit ExperimentChartWidget(QWidget *parent = nullptr);

    void setResult(std::shared_ptr<const ExperimentResult> result);
    /// Many days instead (SPEC §15): success and censored time by day.
    void setDays(std::shared_ptr<const DaysExperimentResult> days);
    QSize sizeHint() const override { return {900, 330}; }
    QSize minimumSizeHint() const override { return {400, 200}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::shared_ptr<const ExperimentResult> m_result;
    std::shared_ptr<const DaysExperimentResult> m_days;
};

} // namespace musb::ui
