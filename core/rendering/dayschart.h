#pragma once
// The many days (SPEC §15) as a chart: per N a panel of mean success and one of censored time
// over the days, one line per strategy — a learner solid with its learning, dashed without —
// with the oracle and the walk as the bounds; painted with QPainter.

#include "simulation/daysexperiment.h"

#include <QSizeF>
#include <QString>

class QPainter;
class QRectF;

namespace musb::doc {

/// Paints a DaysExperimentResult.
class DaysChart final
{
public:
    /// result must outlive the chart.
    explicit DaysChart(const DaysExperimentResult &result) : m_result(result) {}
    void setTitle(const QString &title) { m_title = title; }

    QSizeF sceneSize() const;
    void paint(QPainter &painter, const QRectF &target) const;
    bool writePng(const QString &path, QString *error = nullptr) const;

private:
    void paintPanel(QPainter &p, const QRectF &frame, int n, bool success) const;

    const DaysExperimentResult &m_result;
    QString m_title;
};

} // namespace musb::doc
