#pragma once
// `musb simulate --png`: the floor (painted by PlanRenderer) with the simulated robot's path, where
// it started and ended, and where it found whom.

#include "model/floor.h"
#include "model/home.h"
#include "simulation/simulator.h"

#include <QSizeF>
#include <QString>

class QPainter;
class QRectF;

namespace musb::doc {

/// Paints one simulation run over the floor.
class SimulationImage final
{
public:
    /// All three must outlive the image.
    SimulationImage(const Home &home, const Floor &floor, const SimulationResult &result);
    void setTitle(const QString &title) { m_title = title; }

    QSizeF sceneSize() const;
    void paint(QPainter &painter, const QRectF &target) const;
    /// PNG at PlanRenderer::kSceneWidth pixels; false and *error on failure.
    bool writePng(const QString &path, QString *error = nullptr) const;

private:
    const Home &m_home;
    const Floor &m_floor;
    const SimulationResult &m_result;
    QString m_title;
};

} // namespace musb::doc
