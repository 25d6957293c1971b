#pragma once
// The path of the plan the robot follows now, drawn on the floor over the preview: the first
// dispatch's and then each replan's, so that the canvas shows what the robot was told last.

#include <QGraphicsPathItem>
#include <QPolygonF>

namespace musb::ui {

/// A view of the robot's current plan: its track (or its nav2 poses), dashed, under the robot.
class RobotPlanItem final : public QGraphicsPathItem
{
public:
    explicit RobotPlanItem(QGraphicsItem *parent = nullptr);

    /// Shows path (map frame, metres); an empty path hides the item.
    void setPlanPath(const QPolygonF &path);
    const QPolygonF &planPath() const { return m_path; }
    /// Its dashed purple line, which the legend under the canvas shows too.
    static QPen linePen();
    /// How many plans it has shown (the first and each replan).
    int plansShown() const { return m_plans; }

private:
    QPolygonF m_path;
    int m_plans = 0;
};

} // namespace musb::ui
