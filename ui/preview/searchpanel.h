#pragma once
// The "Search" dock: whom to find and in which order, when, until when, and from where.

#include "previewsnapshot.h"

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
class QSpinBox;
class QTimeEdit;
class QToolButton;

namespace musb::ui {

class FloorScene;
class PreviewController;

/// Edits PreviewController's query: residents (checked, in list order, drag to reorder, or
/// "Suggest order": earliest available first), date, start, deadline and the robot's start region.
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

public slots:
    /// The robot's reported region (the robot panel calls it); enables "use the robot's position".
    void setRobotRegion(const QString &regionId);
    /// Orders the checked residents earliest available first (core/planning/queryorder.h).
    void suggestOrder();
    void setStartNow();

signals:
    void message(const QString &text);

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
    void onSelectionForPick();
    QListWidgetItem *itemFor(const QString &id) const;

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
    QString m_robotRegion;
    bool m_updating = false;
};

} // namespace musb::ui
