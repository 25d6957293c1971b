#pragma once
// The preview's worker: plans the newest job it is given, on its own thread, in a planning context
// (core/planning/planningcontext.h) kept per home revision and learned behaviour.

#include "previewsnapshot.h"

#include "planning/learnedbehaviour.h"

#include <QObject>

#include <functional>

#include <memory>
#include <mutex>
#include <optional>

namespace musb::ui {

/// One input to plan: a copy of the home at a revision and the query, stamped with the time of
/// the change that made it (a steady clock shared with the controller, in ns).
struct PreviewJob final
{
    quint64 generation = 0;
    quint64 homeRevision = 0;
    Home home;
    std::shared_ptr<const LearnedBehaviour> learned; ///< null: uniform L_l
    Query query;
    PlannerId planner = PlannerId::MusbBelief;
    qint64 changedNs = 0;
};

/// The hand-over between the GUI and the worker: only the newest job waits; a newer one
/// replaces it, so a burst that outruns the planner costs one plan, for the last state.
struct PreviewJobSlot final
{
    std::mutex mutex;
    std::optional<PreviewJob> pending;
    /// ns on the controller's clock, read on the worker thread for latencyMs.
    std::function<qint64()> now;
};

/// Lives on the worker thread; Planner is not thread-safe per instance, so it has its own.
class PreviewWorker final : public QObject
{
    Q_OBJECT
public:
    explicit PreviewWorker(std::shared_ptr<PreviewJobSlot> slot);
    ~PreviewWorker() override;

    /// Plans the pending job, if any (one synchronous step; the controller queues calls to it).
    Q_INVOKABLE void runPending();
    /// The snapshot for one job (validation, the cached Precomputation, the plan).
    SnapshotPtr plan(const PreviewJob &job);

signals:
    void finished(const musb::ui::SnapshotPtr &snapshot);

private:
    struct Cache;
    void ensurePrecomputation(const PreviewJob &job);

    std::shared_ptr<PreviewJobSlot> m_slot;
    std::unique_ptr<Cache> m_cache;
};

} // namespace musb::ui
