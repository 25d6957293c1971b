#include "leveloverview.h"
#include "localeformat.h"

#include "heatmap.h"
#include "previewcontroller.h"
#include "previewexport.h"
#include "previewoverlay.h"

#include "planning/planstep.h"
#include "rendering/planrenderer.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace musb::ui {

LevelOverview::LevelOverview(PreviewController *controller, PreviewOverlay *overlay, QWidget *parent)
    : QWidget(parent)
    , m_controller(controller)
    , m_overlay(overlay)
{
    setObjectName(QStringLiteral("LevelOverview"));
    setMinimumHeight(120);
    connect(controller, &PreviewController::snapshotChanged, this, [this] {
        m_step = -1;
        refresh();
    });
    connect(controller, &PreviewController::timeChanged, this, &LevelOverview::refresh);
    refresh();
}

QSize LevelOverview::sizeHint() const
{
    return {720, 220};
}

std::vector<double> LevelOverview::soughtChance(const PreviewSnapshot &s, Seconds t)
{
    if (!s.pre || !s.plan || s.plan->residents.empty())
        return {};
    const Floor &floor = s.pre->floor();
    std::vector<double> chance(size_t(floor.levelCount()), 0.0);
    for (int resident : s.plan->residents) {
        const HeatValues l = Heatmap::evaluate(s, HeatMode::Combined, resident, t);
        double total = 0;
        std::vector<double> mass(chance.size(), 0.0);
        for (size_t r = 0; r < l.values.size(); ++r) {
            mass[size_t(floor.level(RegionIndex(r)))] += l.values[r];
            total += l.values[r];
        }
        for (size_t level = 0; level < chance.size() && total > 0; ++level)
            chance[level] += mass[level] / total / double(s.plan->residents.size());
    }
    return chance;
}

void LevelOverview::refresh()
{
    // Only what is seen costs: a hidden overview (a one-level home's) is not worked out at all.
    if (!isVisible())
        return;
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->plan) {
        m_chances.clear();
        update();
        return;
    }
    // The likelihoods change once per planner step (Δt).
    const Seconds dt = s->pre->home().params.dt;
    const long long step = planStepIndex(m_controller->time(), s->query.start, dt);
    if (step != m_step) {
        m_step = step;
        m_chances = soughtChance(*s, s->query.start + std::max(0LL, step) * dt);
    }
    update();
}

void LevelOverview::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->pre || s->pre->floor().levelCount() < 2) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   !s || !s->pre ? tr("No plan to show yet: choose residents to find in the Search panel.")
                                 : tr("This home has one level: the canvas shows all of it."));
        return;
    }
    doc::PlanRenderer renderer;
    PreviewExport::setUp(renderer, *s, m_controller->time(), &m_overlay->heat());
    std::vector<QString> notes;
    for (double c : m_chances)
        notes.push_back(tr("sought residents here: %1%").arg(localeformat::number(c * 100, 0)));
    renderer.setLevelNotes(std::move(notes));
    p.setRenderHint(QPainter::Antialiasing);
    // The levels only: the legend and the timeline are under the canvas already. The scene is
    // scaled so that its floor fills the widget, the rest clipped away.
    const QRectF area = renderer.floorArea();
    const QSizeF scene = renderer.sceneSize();
    const qreal scale = std::min(width() / area.width(), height() / area.height());
    const QPointF offset = QPointF((width() - area.width() * scale) / 2, (height() - area.height() * scale) / 2)
                           - area.topLeft() * scale;
    p.setClipRect(rect());
    renderer.paint(p, QRectF(offset, scene * scale));
}

void LevelOverview::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_step = -1;
    refresh();
}

void LevelOverview::mousePressEvent(QMouseEvent *event)
{
    const SnapshotPtr s = m_controller->current();
    if (!s || !s->pre || event->button() != Qt::LeftButton)
        return;
    // The levels lie side by side, bottom floor first, filling the width: the column clicked.
    const int levels = s->pre->floor().levelCount();
    if (levels > 1)
        emit levelRequested(std::clamp(int(event->position().x() / width() * levels), 0, levels - 1));
}

} // namespace musb::ui
