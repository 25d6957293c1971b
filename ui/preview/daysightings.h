#pragma once
// The preview date's detections of the open home (SPEC §15): the robot's and those staff report,
// kept in the home's own database (or, for a home from a file, for this session only), handed to
// the preview's query so that it plans with them, and recorded or removed undoably.

#include "model/date.h"
#include "model/home.h"

#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <vector>

class QTimer;
class QUndoStack;

namespace musb::store {
class Store;
}

namespace musb::ui {

class PreviewController;

/// The day's sightings: what the Search panel lists and the preview plans with. Recording and
/// removing are commands on its own undo stack (a sighting is not an edit of the home: it does not
/// make the home unsaved, and the home's undo does not take it back).
class DaySightings final : public QObject
{
    Q_OBJECT
public:
    explicit DaySightings(PreviewController *preview, QObject *parent = nullptr);
    ~DaySightings() override;

    /// The open home's database and its name there (null: a home from a file, nothing is kept).
    /// Reads the preview date's detections; the undo history goes (it was of another home).
    void setDatabase(std::shared_ptr<store::Store> store, const QString &home);
    /// Whether the sightings are kept in a database (else for this session only).
    bool isKept() const { return m_store != nullptr; }
    /// With a database, how often the day's detections are read again, so that those recorded or
    /// taken back elsewhere (another workstation, `musb detect`) reach the list and the preview.
    void setPollInterval(int ms);
    Date date() const { return m_date; }
    /// The day's detections, oldest first.
    const std::vector<Detection> &detections() const { return m_list; }
    QUndoStack *undoStack() const { return m_undo; }

    /// Records a sighting of the preview's date (undoable); false with failed() if it was refused.
    bool record(const Detection &sighting);
    /// Removes the day's index-th detection (undoable).
    bool remove(int index);
    /// A detection the robot reported during its search: its search keeps it in the database, the
    /// list and the preview take it here.
    void noteRobotDetection(const Detection &detection);

    /// What the commands do: add or take out one detection of date, in the store and the list.
    bool insert(const Date &date, const Detection &detection);
    bool erase(const Date &date, const Detection &detection);

signals:
    /// The list changed (a sighting, an undo, another date or home).
    void changed();
    /// A sighting was recorded (also when an undone one is redone, or a removal undone): a running
    /// search takes it.
    void sightingRecorded(const musb::Detection &sighting);
    /// A sighting was taken out (removed, or its recording undone): a running search lets go of it.
    void sightingRemoved(const musb::Detection &sighting);
    /// A database refused a change or could not be read; a message the user can act on.
    void failed(const QString &message);

private:
    /// Reads the day's list again. Polled: quiet when the database cannot be read (the next open
    /// or change of date says why), and nothing when the list is unchanged.
    enum class Reading { Told, Polled };
    void reload(Reading reading = Reading::Told);
    void showInPreview();

    PreviewController *m_preview;
    QUndoStack *m_undo;
    std::shared_ptr<store::Store> m_store;
    QString m_home;
    Date m_date;
    std::vector<Detection> m_list;
    std::map<Date, std::vector<Detection>> m_session; ///< without a database: the session's own
    bool m_applying = false; ///< handing the list to the preview (its queryChanged is ours)
    QTimer *m_poll;
};

} // namespace musb::ui
