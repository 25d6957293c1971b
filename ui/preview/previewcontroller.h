#pragma once
// The preview's model: the current query, the scrubbed time, and the newest plan, planned in the
// background on every change of the home or the query, coalesced while the user is still editing.

#include "previewsnapshot.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

class QThread;

namespace musb::doc {
class EditorDocument;
struct ChangeEvent;
}

namespace musb::ui {

class PreviewWorker;
struct PreviewJobSlot;

/// Owns the query and the time; plans on a worker thread; emits only results newer than the
/// one shown (a result for older input never replaces a newer one).
class PreviewController final : public QObject
{
    Q_OBJECT
public:
    explicit PreviewController(doc::EditorDocument *document, QObject *parent = nullptr);
    ~PreviewController() override;

    /// The query being previewed (find, start, deadline, from, date, seen).
    const Query &query() const;
    void setQuery(const Query &query);
    /// The newest snapshot shown (null before the first plan).
    SnapshotPtr current() const;
    /// The planner the preview plans with (SPEC §13: musb-belief by default).
    PlannerId planner() const { return m_plannerKind; }
    void setPlanner(PlannerId kind);

    /// The scrubbed time, within [query.start, query.deadline].
    Seconds time() const;
    void setTime(Seconds t);

    doc::EditorDocument *document() const { return m_doc; }
    /// The generation of the newest input (home or query); current() catches up with it.
    quint64 generation() const { return m_generation; }
    /// True from an input change until the snapshot for it is shown.
    bool isPlanning() const;
    /// How long input must rest before planning starts (ms, default 30).
    void setCoalesceInterval(int ms) { m_coalesce.setInterval(ms); }
    /// A query for "now": today, the current minute, one hour (or until midnight), nobody yet.
    static Query defaultQuery();
    /// L_l (Eq. 5–6) learned for this home, e.g. from the database it was opened from; null for
    /// uniform. It must cover the home's regions; a floor edit that changes them drops it.
    void setLearnedBehaviour(std::shared_ptr<const LearnedBehaviour> learned);
    const std::shared_ptr<const LearnedBehaviour> &learnedBehaviour() const { return m_learned; }

public slots:
    /// Results arrive here (queued from the worker); one older than the one shown is dropped.
    /// Returns whether it was shown.
    bool acceptSnapshot(const musb::ui::SnapshotPtr &snapshot);
    /// Plans again now for the current input (skipping the coalescing delay).
    void replanNow();

signals:
    /// A new plan (or a failure) for the newest input.
    void snapshotChanged(const musb::ui::SnapshotPtr &snapshot);
    void timeChanged(musb::Seconds t);
    /// Planning started for a new input (the view may show "planning…").
    void planningStarted(quint64 generation);
    /// The query changed (by setQuery, or residents pruned after they left the home).
    void queryChanged(const musb::Query &query);
    void plannerChanged(musb::PlannerId kind);

private:
    void onDocumentChanged(const doc::ChangeEvent &event);
    void inputChanged(bool homeChanged);
    void dispatch();
    bool pruneQuery();

    doc::EditorDocument *m_doc;
    std::shared_ptr<const LearnedBehaviour> m_learned;
    Query m_query;
    PlannerId m_plannerKind = PlannerId::MusbBelief;
    Seconds m_time = 0;
    SnapshotPtr m_current;
    quint64 m_generation = 0;
    quint64 m_homeRevision = 0;
    QTimer m_coalesce;
    /// An edit of the home after a rest is planned as soon as the event that made it is done
    /// (all the changes of that event together), not after the coalescing pause.
    QTimer m_afterEvent;
    int m_maxDelay = 250; ///< ms: the longest a burst of changes (a drag) may postpone planning
    QElapsedTimer m_clock;      ///< one clock for change and result times
    qint64 m_changedNs = 0;     ///< when the newest input change happened
    qint64 m_burstStartNs = -1; ///< when the pending (not yet dispatched) burst began
    QThread *m_thread = nullptr;
    PreviewWorker *m_worker = nullptr;
    std::shared_ptr<PreviewJobSlot> m_slot;
};

} // namespace musb::ui
