#pragma once
// A strip of the plan's actions (drive / search / rest per room) against time, under the canvas;
// a click or drag on it asks for that time.

#include "previewsnapshot.h"

#include "document/plansequence.h"

#include <QWidget>

#include <vector>

namespace musb::ui {

/// Paints planSequences() of the shown plan with a time axis and the scrubbed time's cursor.
class PlanTimeline final : public QWidget
{
    Q_OBJECT
public:
    explicit PlanTimeline(QWidget *parent = nullptr);

    void setSnapshot(const SnapshotPtr &snapshot);
    void setTime(Seconds t);
    /// The time at a widget x (clamped to the plan's window), and back.
    Seconds timeAt(qreal x) const;
    qreal xAt(Seconds t) const;
    /// The plan's sequences as the strip shows them, and how it names one: short in the bar,
    /// long in its tooltip ("Lift A → First floor, 13:42–13:44" for a ride).
    const std::vector<doc::PlanSequence> &sequences() const { return m_sequences; }
    /// longForm: what, where (by name) and when, for the tooltip; else where alone, by name when
    /// named, else by id.
    QString label(const doc::PlanSequence &s, bool longForm, bool named = false) const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void timeRequested(musb::Seconds t);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    bool event(QEvent *event) override;

private:
    QRectF barRect() const;
    Seconds start() const;
    Seconds end() const;
    const doc::PlanSequence *sequenceAt(qreal x) const;

    SnapshotPtr m_snapshot;
    std::vector<doc::PlanSequence> m_sequences;
    Seconds m_time = 0;
};

} // namespace musb::ui
