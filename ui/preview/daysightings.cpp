#include "daysightings.h"

#include "editing/editordocument.h"
#include "previewcontroller.h"
#include "store/store.h"

#include <QCoreApplication>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <utility>

namespace musb::ui {

namespace {

QString residentName(const Home &home, const std::string &id)
{
    const Resident *r = home.findResident(id);
    return QString::fromStdString(r && !r->name.empty() ? r->name : id);
}

/// Adds one detection of a date; undo takes it out again.
class RecordSighting final : public QUndoCommand
{
public:
    RecordSighting(DaySightings &sightings, const Date &date, const Detection &sighting, const QString &who)
        : QUndoCommand(QCoreApplication::translate("musb::ui::DaySightings", "Record sighting of %1").arg(who))
        , m_sightings(sightings), m_date(date), m_sighting(sighting)
    {}
    void redo() override
    {
        if (!m_sightings.insert(m_date, m_sighting))
            setObsolete(true);
    }
    void undo() override { m_sightings.erase(m_date, m_sighting); }

private:
    DaySightings &m_sightings;
    Date m_date;
    Detection m_sighting;
};

/// Takes one detection of a date out; undo puts it back.
class RemoveSighting final : public QUndoCommand
{
public:
    RemoveSighting(DaySightings &sightings, const Date &date, const Detection &detection, const QString &who)
        : QUndoCommand(QCoreApplication::translate("musb::ui::DaySightings", "Remove sighting of %1").arg(who))
        , m_sightings(sightings), m_date(date), m_detection(detection)
    {}
    void redo() override
    {
        if (!m_sightings.erase(m_date, m_detection))
            setObsolete(true);
    }
    void undo() override { m_sightings.insert(m_date, m_detection); }

private:
    DaySightings &m_sightings;
    Date m_date;
    Detection m_detection;
};

} // namespace

DaySightings::DaySightings(PreviewController *preview, QObject *parent)
    : QObject(parent)
    , m_preview(preview)
    , m_undo(new QUndoStack(this))
    , m_date(preview->query().date)
    , m_poll(new QTimer(this))
{
    m_poll->setInterval(5000);
    connect(m_poll, &QTimer::timeout, this, [this] { reload(Reading::Polled); });
    // A query set from elsewhere (another date, a search restored at start) plans with that
    // day's detections: the day's list is the one place they come from.
    connect(preview, &PreviewController::queryChanged, this, [this](const Query &q) {
        if (m_applying)
            return;
        if (q.date != m_date) {
            m_date = q.date;
            reload();
        } else if (q.seen != m_list) {
            showInPreview();
        }
    });
}

DaySightings::~DaySightings() = default;

void DaySightings::setDatabase(std::shared_ptr<store::Store> store, const QString &home)
{
    m_store = std::move(store);
    m_home = home;
    m_session.clear();
    m_undo->clear();
    m_date = m_preview->query().date;
    reload();
    if (m_store)
        m_poll->start();
    else
        m_poll->stop();
}

void DaySightings::setPollInterval(int ms)
{
    m_poll->setInterval(ms);
}


bool DaySightings::record(const Detection &sighting)
{
    const int before = m_undo->count();
    m_undo->push(new RecordSighting(*this, m_date, sighting, residentName(m_preview->document()->home(), sighting.resident)));
    return m_undo->count() > before;
}

bool DaySightings::remove(int index)
{
    if (index < 0 || index >= int(m_list.size()))
        return false;
    const Detection d = m_list[std::size_t(index)];
    const int before = m_undo->count();
    m_undo->push(new RemoveSighting(*this, m_date, d, residentName(m_preview->document()->home(), d.resident)));
    return m_undo->count() > before;
}

void DaySightings::noteRobotDetection(const Detection &detection)
{
    if (m_preview->query().date != m_date)
        return;
    if (!m_store)
        m_session[m_date].push_back(detection);
    m_list.push_back(detection);
    std::stable_sort(m_list.begin(), m_list.end(), [](const Detection &a, const Detection &b) { return a.time < b.time; });
    showInPreview();
}

bool DaySightings::insert(const Date &date, const Detection &detection)
{
    try {
        if (m_store)
            m_store->addDetections(m_home, date, {detection});
        else
            m_session[date].push_back(detection);
    } catch (const std::exception &e) {
        emit failed(tr("The sighting was not recorded: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    if (date == m_date)
        reload();
    emit sightingRecorded(detection);
    return true;
}

bool DaySightings::erase(const Date &date, const Detection &detection)
{
    try {
        if (m_store) {
            if (!m_store->removeDetection(m_home, date, detection))
                return false;
        } else {
            std::vector<Detection> &day = m_session[date];
            const auto it = std::find(day.rbegin(), day.rend(), detection);
            if (it == day.rend())
                return false;
            day.erase(std::next(it).base());
        }
    } catch (const std::exception &e) {
        emit failed(tr("The sighting was not removed: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    if (date == m_date)
        reload();
    emit sightingRemoved(detection);
    return true;
}

void DaySightings::reload(Reading reading)
{
    std::vector<Detection> list;
    if (m_store) {
        try {
            list = m_store->detections(m_home, m_date);
        } catch (const std::exception &e) {
            if (reading == Reading::Polled)
                return; // a poll every few seconds would say it every few seconds
            emit failed(tr("The day's detections could not be read: %1").arg(QString::fromUtf8(e.what())));
        }
    } else if (const auto it = m_session.find(m_date); it != m_session.end()) {
        list = it->second;
        std::stable_sort(list.begin(), list.end(), [](const Detection &a, const Detection &b) { return a.time < b.time; });
    }
    if (reading == Reading::Polled && list == m_list)
        return;
    m_list = std::move(list);
    showInPreview();
}

void DaySightings::showInPreview()
{
    if (m_preview->query().seen != m_list) {
        Query q = m_preview->query();
        q.seen = m_list;
        const bool was = std::exchange(m_applying, true);
        m_preview->setQuery(q);
        m_applying = was;
    }
    emit changed();
}

} // namespace musb::ui
