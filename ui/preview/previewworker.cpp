#include "previewworker.h"

#include "model/error.h"
#include "planning/planningcontext.h"

#include <QElapsedTimer>

#include <exception>
#include <optional>

namespace musb::ui {

/// The planning context of one home revision and learned behaviour, the day's Precomputation
/// from it with the faults found making it, and the planner over it.
struct PreviewWorker::Cache final
{
    std::unique_ptr<PlanningContext> context;
    std::optional<Date> date;
    Issues validation;
    std::shared_ptr<const Precomputation> pre;
    std::unique_ptr<SearchPlanner> planner; ///< over *pre; destroyed before pre is replaced
};

PreviewWorker::PreviewWorker(std::shared_ptr<PreviewJobSlot> slot)
    : m_slot(std::move(slot))
{
}

PreviewWorker::~PreviewWorker() = default;

void PreviewWorker::runPending()
{
    std::optional<PreviewJob> job;
    {
        std::lock_guard lock(m_slot->mutex);
        job.swap(m_slot->pending);
    }
    if (job) // superseded jobs were replaced in the slot and are never planned
        emit finished(plan(*job));
}

void PreviewWorker::ensurePrecomputation(const PreviewJob &job)
{
    if (!m_cache)
        m_cache = std::make_unique<Cache>();
    Cache &c = *m_cache;
    const bool newContext = !c.context || !c.context->isFor(job.homeRevision, job.learned);
    if (!newContext && c.date == job.query.date)
        return;
    c.planner.reset(); // the old planner refers to the old Precomputation
    c.pre.reset();
    if (newContext)
        c.context = std::make_unique<PlanningContext>(job.home, job.learned, job.homeRevision);
    c.date = job.query.date;
    // The validation does not depend on the date: the context keeps it per revision.
    c.validation = c.context->validation();
    if (hasErrors(c.validation))
        return;
    try {
        c.pre = c.context->precomputation(job.query.date);
        c.planner = std::make_unique<SearchPlanner>(*c.pre, job.planner);
    } catch (const InputError &e) {
        c.validation.insert(c.validation.end(), e.issues().begin(), e.issues().end());
    } catch (const std::exception &e) {
        c.validation.push_back(Issue::error({}, e.what()));
    }
}

SnapshotPtr PreviewWorker::plan(const PreviewJob &job)
{
    auto snapshot = std::make_shared<PreviewSnapshot>();
    snapshot->generation = job.generation;
    snapshot->query = job.query;
    snapshot->planner = job.planner;
    ensurePrecomputation(job);
    if (m_cache->pre && (!m_cache->planner || m_cache->planner->kind() != job.planner))
        m_cache->planner = std::make_unique<SearchPlanner>(*m_cache->pre, job.planner); // the user switched
    snapshot->pre = m_cache->pre;
    snapshot->issues = m_cache->validation;
    if (!m_cache->pre) {
        snapshot->issues.insert(snapshot->issues.begin(),
                                Issue::error({}, tr("no plan: the home has faults (see Problems)").toStdString()));
    } else if (job.query.find.empty()) {
        snapshot->issues.insert(snapshot->issues.begin(), Issue::warning({}, tr("choose the residents to find").toStdString()));
    } else {
        QElapsedTimer timer;
        timer.start();
        try {
            auto plan = std::make_shared<Plan>(m_cache->planner->plan(job.query));
            snapshot->issues.insert(snapshot->issues.end(), plan->warnings.begin(), plan->warnings.end());
            snapshot->plan = std::move(plan);
        } catch (const InputError &e) {
            snapshot->issues.insert(snapshot->issues.begin(), e.issues().begin(), e.issues().end());
        } catch (const std::exception &e) {
            snapshot->issues.insert(snapshot->issues.begin(), Issue::error({}, e.what()));
        }
        snapshot->planMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    }
    if (m_slot->now)
        snapshot->latencyMs = static_cast<double>(m_slot->now() - job.changedNs) / 1e6;
    return snapshot;
}

} // namespace musb::ui
