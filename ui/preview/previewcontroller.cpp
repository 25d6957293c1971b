#include "previewcontroller.h"

#include "previewworker.h"

#include "editing/changeevent.h"
#include "editing/editordocument.h"

#include <QDateTime>
#include <QThread>

#include <algorithm>
#include <cmath>

namespace musb::ui {

PreviewController::PreviewController(doc::EditorDocument *document, QObject *parent)
    : QObject(parent)
    , m_doc(document)
    , m_query(defaultQuery())
    , m_slot(std::make_shared<PreviewJobSlot>())
{
    qRegisterMetaType<SnapshotPtr>("musb::ui::SnapshotPtr");
    qRegisterMetaType<musb::Seconds>("musb::Seconds");
    m_clock.start();
    m_slot->now = [clock = m_clock] { return clock.nsecsElapsed(); };
    m_time = m_query.start;

    m_thread = new QThread(this);
    m_thread->setObjectName(QStringLiteral("PreviewWorker"));
    m_worker = new PreviewWorker(m_slot);
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &PreviewWorker::finished, this, &PreviewController::acceptSnapshot, Qt::QueuedConnection);
    m_thread->start();

    m_coalesce.setSingleShot(true);
    m_coalesce.setInterval(30);
    connect(&m_coalesce, &QTimer::timeout, this, &PreviewController::dispatch);
    m_afterEvent.setSingleShot(true);
    m_afterEvent.setInterval(0);
    connect(&m_afterEvent, &QTimer::timeout, this, &PreviewController::dispatch);
    connect(m_doc, &doc::EditorDocument::changed, this, &PreviewController::onDocumentChanged);
    inputChanged(true);
}

PreviewController::~PreviewController()
{
    // A plan in progress finishes (tens of ms); its result is then dropped with the thread.
    m_thread->quit();
    m_thread->wait();
}

Query PreviewController::defaultQuery()
{
    const QDateTime now = QDateTime::currentDateTime();
    Query q;
    q.date = Date{now.date().year(), now.date().month(), now.date().day()};
    q.start = std::floor(now.time().msecsSinceStartOfDay() / 60000.0) * 60;
    q.deadline = std::min(q.start + 3600, kDaySeconds);
    return q;
}

const Query &PreviewController::query() const { return m_query; }
SnapshotPtr PreviewController::current() const { return m_current; }
Seconds PreviewController::time() const { return m_time; }

bool PreviewController::isPlanning() const
{
    return !m_current || m_current->generation < m_generation;
}

void PreviewController::setQuery(const Query &query)
{
    const Seconds oldStart = m_query.start;
    m_query = query;
    pruneQuery();
    emit queryChanged(m_query);
    inputChanged(false);
    // At the start stays at the start; elsewhere the time is clamped into the new window.
    setTime(m_time == oldStart ? m_query.start : m_time);
}

void PreviewController::setPlanner(PlannerId kind)
{
    if (kind == m_plannerKind)
        return;
    m_plannerKind = kind;
    emit plannerChanged(kind);
    inputChanged(false);
}

void PreviewController::setTime(Seconds t)
{
    t = std::clamp(t, m_query.start, std::max(m_query.start, m_query.deadline));
    if (t == m_time)
        return;
    m_time = t;
    emit timeChanged(m_time);
}

void PreviewController::onDocumentChanged(const doc::ChangeEvent &event)
{
    using Kind = doc::ChangeEvent::Kind;
    if (event.kind == Kind::MapChanged)
        return; // the underlay does not change the plan
    if (pruneQuery())
        emit queryChanged(m_query);
    inputChanged(true);
}

bool PreviewController::pruneQuery()
{
    // Residents removed from the home (or renamed) leave the query; so do their detections.
    const Home &home = m_doc->home();
    auto unknown = [&](const std::string &id) { return home.findResident(id) == nullptr; };
    const size_t removed = std::erase_if(m_query.find, unknown)
                           + std::erase_if(m_query.seen, [&](const Detection &d) { return unknown(d.resident); });
    const bool lostFrom = !m_query.from.empty() && !home.findRegion(m_query.from);
    if (lostFrom)
        m_query.from.clear();
    return removed > 0 || lostFrom;
}

void PreviewController::inputChanged(bool homeChanged)
{
    ++m_generation;
    if (homeChanged)
        ++m_homeRevision;
    const qint64 previousNs = m_changedNs;
    m_changedNs = m_clock.nsecsElapsed();
    if (m_afterEvent.isActive())
        return; // the dispatch it waits for takes this change too
    // One edit of the home after a rest (a rename, a class, a door): planned at once, since a
    // single edit is what the preview follows most; a burst of edits (a drag, typing: changes
    // closer together than the coalescing pause) and every query change (a deadline typed key by
    // key) rest the pause first.
    const bool rested = m_burstStartNs < 0 && (m_changedNs - previousNs) / 1000000 >= m_coalesce.interval();
    if (homeChanged && rested) {
        m_afterEvent.start();
        return;
    }
    if (m_burstStartNs < 0)
        m_burstStartNs = m_changedNs;
    // A continuous drag postpones planning by at most m_maxDelay, then shows an intermediate plan.
    if ((m_changedNs - m_burstStartNs) / 1000000 >= m_maxDelay)
        dispatch();
    else
        m_coalesce.start();
}

void PreviewController::setLearnedBehaviour(std::shared_ptr<const LearnedBehaviour> learned)
{
    m_learned = std::move(learned);
    inputChanged(true);
}

void PreviewController::replanNow()
{
    ++m_generation;
    m_changedNs = m_clock.nsecsElapsed();
    dispatch();
}

void PreviewController::dispatch()
{
    m_coalesce.stop();
    m_afterEvent.stop();
    m_burstStartNs = -1;
    PreviewJob job;
    job.generation = m_generation;
    job.homeRevision = m_homeRevision;
    job.home = m_doc->home();
    job.learned = m_learned; // the planning context sets it aside if it no longer covers the floor
    job.query = m_query;
    job.planner = m_plannerKind;
    job.changedNs = m_changedNs;
    {
        std::lock_guard lock(m_slot->mutex);
        m_slot->pending = std::move(job);
    }
    emit planningStarted(m_generation);
    QMetaObject::invokeMethod(m_worker, &PreviewWorker::runPending, Qt::QueuedConnection);
}

bool PreviewController::acceptSnapshot(const SnapshotPtr &snapshot)
{
    if (!snapshot || (m_current && snapshot->generation <= m_current->generation))
        return false;
    m_current = snapshot;
    emit snapshotChanged(m_current);
    return true;
}

} // namespace musb::ui
