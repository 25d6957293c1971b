#pragma once
// The studio's schedule import: which calendars, a preview of what changes, the mapping fixed in
// place, applied as one undo step (doc::ImportSchedules). The work is calendar::previewImport.

#include "calendar/calendarmapping.h"
#include "calendar/scheduleimport.h"

#include <QDialog>

#include <functional>

class QComboBox;
class QDateEdit;
class QDialogButtonBox;
class QLabel;
class QSpinBox;
class QTabWidget;
class QTableWidget;
class QTreeWidget;

namespace musb::doc {
class EditorDocument;
}

namespace musb::ui {

/// Previews importing calendar files into the edited home and applies the import on OK.
class ScheduleImportDialog final : public QDialog
{
    Q_OBJECT
public:
    ScheduleImportDialog(doc::EditorDocument *document, const QStringList &files, QWidget *parent = nullptr);

    const calendar::ImportPreview &preview() const { return m_preview; }
    const calendar::CalendarMapping &mapping() const { return m_mapping; }
    /// Maps a calendar name (e-mail, category, summary) to a resident id (empty: leave it out).
    void mapPerson(const QString &key, const QString &residentId);
    /// Maps a LOCATION to a region id (empty: no mapping).
    void mapPlace(const QString &key, const QString &regionId);
    void accept() override;

    /// Asks for a file and writes the home's (or one resident's) schedules as .ics or .csv.
    static void exportSchedules(QWidget *parent, const doc::HomeDocument &home, const QString &resident = {});

private:
    void addFiles();
    void readFiles(const QStringList &files);
    void refresh();
    void fillChanges();
    void fillProblems();
    void fillPeople();
    void fillPlaces();
    using MapKey = void (ScheduleImportDialog::*)(const QString &key, const QString &id);
    /// Fills a mapping table: a row per key with what the files hold of it, and in its last column
    /// the combo `choice` builds for the key; choosing in it maps the key with `map`.
    void fillMapping(QTableWidget *table, const QStringList &keys, const std::vector<calendar::Unmatched> &unmatched,
                     MapKey map, const std::function<QComboBox *(const QString &key)> &choice);

    doc::EditorDocument *m_document;
    QStringList m_files;
    std::vector<calendar::ImportSource> m_sources;
    QStringList m_readErrors;
    calendar::CalendarMapping m_mapping;
    calendar::ImportPreview m_preview;
    QStringList m_peopleKeys; ///< rows of the people table: unmatched now, or mapped in this dialog
    QStringList m_placeKeys;

    QLabel *m_filesLabel;
    QDateEdit *m_from;
    QSpinBox *m_days;
    QComboBox *m_timeZone;
    QLabel *m_summary;
    QTabWidget *m_tabs;
    QTreeWidget *m_changes;
    QTreeWidget *m_problems;
    QTableWidget *m_people;
    QTableWidget *m_places;
    QDialogButtonBox *m_buttons;
};

} // namespace musb::ui
