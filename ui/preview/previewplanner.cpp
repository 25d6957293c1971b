#include "previewplanner.h"

#include "model/error.h"
#include "model/validation.h"

#include <QElapsedTimer>

#include <exception>

namespace musb::ui {

/// The Precomputation of one home revision and date, with its validation and its Planner.
struct PreviewPlanner::Cache final
{
    quint64 revision = 0;
    Date date;
    std::shared_ptr<const LearnedBehaviour> learned;
    Issues validation;
    std::shared_ptr<const Precomputation> pre;
    std::unique_ptr<SearchPlanner> planner; ///< over *pre; destroyed before pre is replaced
};

PreviewPlanner::PreviewPlanner(std::shared_ptr<PreviewJobSlot> slot)
    : m_slot(std::move(slot))
{
}

PreviewPlanner::~PreviewPlanner() = default;

void PreviewPlanner::runPending()
{
    std::optional<PreviewJob> job;
    {
        std::lock_guard lock(m_slot->mutex);
        job.swap(m_slot->pending);
    }
    if (job) // superseded jobs were replaced in the slot and are never planned
        emit finished(plan(*job));
}

void PreviewPlanner::ensurePrecomputation(const PreviewJob &job)
{
    if (m_cache && m_cache->revision == job.homeRevision && m_cache->date == job.query.date
        && m_cache->learned == job.learned)
        return;
    auto cache = std::make_unique<Cache>();
    cache->revision = job.homeRevision;
    cache->date = job.query.date;
    cache->learned = job.learned;
    // Reuse the validation when only the date changed: it does not depend on it.
    cache->validation = m_cache && m_cache->revision == job.homeRevision ? m_cache->validation : validate(job.home);
    m_cache.reset(); // the old Planner refers to the old Precomputation
    if (!hasErrors(cache->validation)) {
        try {
            cache->pre = std::make_shared<const Precomputation>(job.home, job.query.date, job.learned.get());
            cache->planner = std::make_unique<SearchPlanner>(*cache->pre, job.planner);
            ++m_builds;
        } catch (const InputError &e) {
            cache->validation.insert(cache->validation.end(), e.issues().begin(), e.issues().end());
        } catch (const std::exception &e) {
            cache->validation.push_back(Issue::error({}, e.what()));
        }
    }
    m_cache = std::move(cache);
}

SnapshotPtr PreviewPlanner::plan(const PreviewJob &job)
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
