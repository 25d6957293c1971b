#pragma once
// The "Search" dock: whom to find and in which order, when, until when, and from where.

#include "previewsnapshot.h"

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QRadioButton;
class QScrollArea;
class QSpinBox;
class QTabWidget;
class QTimeEdit;
class QToolButton;
class QTreeWidget;

namespace musb::ui {

class DaySightings;
class FloorScene;
class PreviewController;
class SightingDialog;

/// Edits PreviewController's query: residents (checked, in list order, drag to reorder, or
/// "Suggest order": earliest available first), date, start, deadline and the robot's start region;
/// lists the day's sightings (the robot's and staff's) and records one with "Seen…".
class SearchPanel final : public QWidget
{
    Q_OBJECT
public:
    SearchPanel(PreviewController *controller, FloorScene *scene, QWidget *parent = nullptr);

    QListWidget *residentList() const { return m_list; }
    QCheckBox *useRobotCheck() const { return m_useRobot; }
    /// Checks the residents with these ids, in this order, above the others (as a user would).
    void setResidents(const QStringList &ids);
    /// The ids checked, in list order.
    QStringList checkedResidents() const;

    /// How the user gives the deadline: "after N min" follows the start, "at HH:MM" stays put.
    enum class DeadlineMode { AfterMinutes, AtTime };
    DeadlineMode deadlineMode() const;
    void setDeadlineMode(DeadlineMode mode);

    /// The day's sightings the panel lists and records into (SPEC §15).
    void setSightings(DaySightings *sightings);
    QTreeWidget *sightingList() const { return m_sightingList; }
    QPushButton *seenButton() const { return m_seen; }
    QPushButton *removeSightingButton() const { return m_removeSighting; }
    /// The "Seen…" dialog while it is open.
    SightingDialog *sightingDialog() const;

public slots:
    /// The robot's reported region (the robot panel calls it); enables "use the robot's position".
    void setRobotRegion(const QString &regionId);
    /// Orders the checked residents earliest available first (core/planning/queryorder.h).
    void suggestOrder();
    void setStartNow();
    /// "Seen…": asks who was seen in region (empty: the selected room, else the robot's start)
    /// and when, and records it as a staff sighting of the preview's date.
    void recordSighting(const QString &regionId = {});
    /// Removes the sighting selected in the list (undoable).
    void removeSelectedSighting();

signals:
    void message(const QString &text);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void buildUi();
    void refillResidents();
    void refillRegions();
    void applyQuery(const Query &query);
    void pushQuery();
    /// Checks and orders the residents in the list without pushing a query.
    void checkResidents(const QStringList &ids);
    void chooseDeadlineMode(DeadlineMode mode);
    void applyFilter();
    void showSnapshot(const SnapshotPtr &snapshot);
    void fitStatus();
    void onSelectionForPick();
    QListWidgetItem *itemFor(const QString &id) const;
    void showSightings();

    PreviewController *m_controller;
    FloorScene *m_scene;
    QLineEdit *m_filter = nullptr;
    QListWidget *m_list = nullptr;
    QPushButton *m_suggest = nullptr;
    QDateEdit *m_date = nullptr;
    QTimeEdit *m_start = nullptr;
    QRadioButton *m_byTime = nullptr;
    QRadioButton *m_byMinutes = nullptr;
    QTimeEdit *m_deadline = nullptr;
    QSpinBox *m_minutes = nullptr;
    QComboBox *m_from = nullptr;
    QToolButton *m_pick = nullptr;
    QCheckBox *m_useRobot = nullptr;
    QLabel *m_status = nullptr;
    QScrollArea *m_statusArea = nullptr; ///< the summary and warnings, scrolling beyond a few lines
    QTabWidget *m_lists = nullptr; ///< the residents to find, the day's sightings
    QTreeWidget *m_sightingList = nullptr;
    QPushButton *m_seen = nullptr;
    QPushButton *m_removeSighting = nullptr;
    QToolButton *m_undoSighting = nullptr;
    QToolButton *m_redoSighting = nullptr;
    DaySightings *m_sightings = nullptr;
    QPointer<SightingDialog> m_dialog;
    QString m_robotRegion;
    bool m_updating = false;
};

} // namespace musb::ui
