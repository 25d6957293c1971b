#pragma once
// The paper's Fig. 5 from an experiment: success rate over the deadline, one line per strategy
// (± one standard error), one panel per N; painted with QPainter (no Qt Charts: no Widgets).

#include "simulation/experiment.h"

#include <QColor>
#include <QSizeF>
#include <QString>

#include <string>

class QPainter;
class QRectF;

namespace musb::doc {

/// Paints an ExperimentResult's cells as line charts.
class ExperimentChart final
{
public:
    /// result must outlive the chart.
    explicit ExperimentChart(const ExperimentResult &result);
    void setTitle(const QString &title) { m_title = title; }

    QSizeF sceneSize() const;
    void paint(QPainter &painter, const QRectF &target) const;
    /// PNG at sceneSize() pixels; false and *error on failure.
    bool writePng(const QString &path, QString *error = nullptr) const;

    /// A fixed colour per strategy name, so that every chart draws a strategy alike.
    static QColor strategyColour(const std::string &strategy);

private:
    void paintPanel(QPainter &p, const QRectF &frame, int n) const;
    void paintLegend(QPainter &p, const QRectF &frame) const;

    const ExperimentResult &m_result;
    QString m_title;
};

} // namespace musb::doc
