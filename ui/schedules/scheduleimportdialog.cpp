#include "scheduleimportdialog.h"

#include "calendar/csvschedule.h"
#include "calendar/icalendarreader.h"
#include "calendar/icalendarwriter.h"
#include "editing/editordocument.h"
#include "editing/importschedules.h"
#include "document/qtstring.h"
#include "buttonrows.h"
#include "localeformat.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimeZone>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace musb::ui {

namespace {

const QString kEveryone = QStringLiteral("*");

Date dateOf(const QDate &d)
{
    return Date{d.year(), d.month(), d.day()};
}

QTableWidget *mappingTable(const QStringList &headers)
{
    auto *table = new QTableWidget(0, int(headers.size()));
    table->setHorizontalHeaderLabels(headers);
    table->horizontalHeader()->setStretchLastSection(true);
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionMode(QAbstractItemView::NoSelection);
    return table;
}

void setRow(QTableWidget *table, int row, const QString &key, const calendar::Unmatched *u)
{
    table->setItem(row, 0, new QTableWidgetItem(key));
    table->setItem(row, 1, new QTableWidgetItem(u ? QString::number(u->events) : QString()));
    table->setItem(row, 2, new QTableWidgetItem(u ? QStringLiteral("%1 (%2)").arg(u->summary, u->date) : QString()));
}

const calendar::Unmatched *findUnmatched(const std::vector<calendar::Unmatched> &list, const QString &key)
{
    for (const calendar::Unmatched &u : list)
        if (u.key.compare(key, Qt::CaseInsensitive) == 0)
            return &u;
    return nullptr;
}

} // namespace

ScheduleImportDialog::ScheduleImportDialog(doc::EditorDocument *document, const QStringList &files, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_mapping(calendar::mappingOf(document->document()))
    , m_filesLabel(new QLabel)
    , m_from(new QDateEdit(QDate::currentDate()))
    , m_days(new QSpinBox)
    , m_timeZone(new QComboBox)
    , m_summary(new QLabel)
    , m_tabs(new QTabWidget)
    , m_changes(new QTreeWidget)
    , m_problems(new QTreeWidget)
    , m_people(mappingTable({tr("Calendar name"), tr("Events"), tr("First event"), tr("Resident")}))
    , m_places(mappingTable({tr("Location"), tr("Events"), tr("First event"), tr("Region")}))
    , m_buttons(okCancelButtons(this))
{
    setWindowTitle(tr("Import schedules from calendars"));
    m_filesLabel->setWordWrap(true);
    auto *addButton = new QPushButton(tr("&Add files…"));
    connect(addButton, &QPushButton::clicked, this, &ScheduleImportDialog::addFiles);
    auto *filesRow = new QHBoxLayout;
    filesRow->addWidget(m_filesLabel, 1);
    filesRow->addWidget(addButton);

    m_from->setCalendarPopup(true);
    localeformat::setDateEditFormat(m_from);
    m_days->setRange(1, 3660);
    m_days->setValue(56);
    m_days->setSuffix(tr(" days"));
    m_timeZone->setEditable(true);
    for (const QByteArray &id : QTimeZone::availableTimeZoneIds())
        m_timeZone->addItem(QString::fromUtf8(id));
    m_timeZone->setCurrentText(calendar::timeZoneOf(document->document()));
    auto *windowRow = new QHBoxLayout;
    windowRow->addWidget(m_from);
    windowRow->addWidget(new QLabel(tr("for")));
    windowRow->addWidget(m_days);
    windowRow->addStretch();
    auto *form = new QFormLayout;
    form->addRow(tr("Files:"), filesRow);
    form->addRow(tr("Dates covered:"), windowRow);
    form->addRow(tr("Home's time zone:"), m_timeZone);

    m_changes->setHeaderLabels({tr("Resident"), tr("Item"), tr("When"), tr("Details"), tr("Calendar UID")});
    m_problems->setHeaderLabels({tr("File"), tr("Event"), tr("Date"), tr("Calendar UID"), tr("Problem")});
    m_problems->setRootIsDecorated(false);
    m_tabs->addTab(m_changes, tr("Changes"));
    m_tabs->addTab(m_problems, tr("Problems"));
    m_tabs->addTab(m_people, tr("People"));
    m_tabs->addTab(m_places, tr("Places"));
    m_summary->setWordWrap(true);

    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("&Import"));

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_summary);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(m_buttons);
    resize(900, 560);

    connect(m_from, &QDateEdit::dateChanged, this, &ScheduleImportDialog::refresh);
    connect(m_days, &QSpinBox::valueChanged, this, &ScheduleImportDialog::refresh);
    connect(m_timeZone, &QComboBox::currentTextChanged, this, &ScheduleImportDialog::refresh);

    readFiles(files);
}

void ScheduleImportDialog::addFiles()
{
    readFiles(QFileDialog::getOpenFileNames(this, tr("Import schedules"), {},
                                            tr("Calendars (*.ics *.csv);;All files (*)")));
}

void ScheduleImportDialog::readFiles(const QStringList &files)
{
    for (const QString &file : files) {
        QString error;
        if (auto source = calendar::readImportSource(file, &error)) {
            m_files << file;
            m_sources.push_back(std::move(*source));
        } else {
            m_readErrors << error;
        }
    }
    refresh();
}

void ScheduleImportDialog::mapPerson(const QString &key, const QString &residentId)
{
    m_mapping.residents.remove(key);
    m_mapping.everyone.removeAll(key);
    if (residentId == kEveryone)
        m_mapping.everyone << key;
    else if (!residentId.isEmpty())
        m_mapping.residents.insert(key, residentId.split(u','));
    if (!m_peopleKeys.contains(key))
        m_peopleKeys << key;
    refresh();
}

void ScheduleImportDialog::mapPlace(const QString &key, const QString &regionId)
{
    m_mapping.regions.remove(key);
    if (!regionId.isEmpty())
        m_mapping.regions.insert(key, regionId);
    if (!m_placeKeys.contains(key))
        m_placeKeys << key;
    refresh();
}

void ScheduleImportDialog::refresh()
{
    doc::HomeDocument working = m_document->document();
    calendar::setTimeZone(working, m_timeZone->currentText().trimmed());
    m_preview = calendar::previewImport(working, m_sources, {m_mapping, {dateOf(m_from->date()), m_days->value()}});
    for (const QString &error : m_readErrors)
        m_preview.problems.push_back({calendar::Problem::Severity::Error, {}, {}, {}, {}, error});
    for (const calendar::Unmatched &u : m_preview.unmatchedPeople)
        if (!m_peopleKeys.contains(u.key))
            m_peopleKeys << u.key;
    for (const calendar::Unmatched &u : m_preview.unmatchedPlaces)
        if (!m_placeKeys.contains(u.key))
            m_placeKeys << u.key;

    QStringList names;
    for (const QString &f : m_files)
        names << QFileInfo(f).fileName();
    m_filesLabel->setText(names.isEmpty() ? tr("No files yet") : names.join(QStringLiteral(", ")));
    fillChanges();
    fillProblems();
    fillPeople();
    fillPlaces();

    const int errors = int(std::count_if(m_preview.problems.begin(), m_preview.problems.end(),
                                         [](const calendar::Problem &p) { return p.isError(); }));
    const bool differs = bool(doc::documentDifference(m_preview.result, m_document->document()));
    QString text = tr("%n to add", "", m_preview.count(calendar::ItemChange::Kind::Added)) + QStringLiteral(", ")
                   + tr("%n to change", "", m_preview.count(calendar::ItemChange::Kind::Changed)) + QStringLiteral(", ")
                   + tr("%n to remove", "", m_preview.count(calendar::ItemChange::Kind::Removed)) + QStringLiteral(", ")
                   + tr("%n unchanged", "", m_preview.unchanged);
    if (m_preview.outsideWindow > 0)
        text += QStringLiteral("; ") + tr("%n event(s) outside the dates covered", "", m_preview.outsideWindow);
    text += QStringLiteral(". ");
    if (errors > 0)
        text += tr("%n problem(s) to fix first (Problems, People, Places); nothing is applied until then.", "", errors);
    else if (!differs)
        text += tr("Nothing to change.");
    else
        text += tr("Import applies it as one step that Undo takes back.");
    m_summary->setText(text);
    m_tabs->setTabText(1, tr("Problems (%1)").arg(m_preview.problems.size()));
    m_tabs->setTabText(2, tr("People (%1)").arg(m_preview.unmatchedPeople.size()));
    m_tabs->setTabText(3, tr("Places (%1)").arg(m_preview.unmatchedPlaces.size()));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(errors == 0 && differs);
}

void ScheduleImportDialog::fillChanges()
{
    m_changes->clear();
    const std::pair<calendar::ItemChange::Kind, QString> groups[] = {
        {calendar::ItemChange::Kind::Added, tr("Added (%n)", "", m_preview.count(calendar::ItemChange::Kind::Added))},
        {calendar::ItemChange::Kind::Changed, tr("Changed (%n)", "", m_preview.count(calendar::ItemChange::Kind::Changed))},
        {calendar::ItemChange::Kind::Removed, tr("Removed (%n)", "", m_preview.count(calendar::ItemChange::Kind::Removed))},
    };
    for (const auto &[kind, title] : groups) {
        auto *group = new QTreeWidgetItem(m_changes, {title});
        group->setFirstColumnSpanned(true);
        for (const calendar::ItemChange &c : m_preview.changes)
            if (c.kind == kind)
                new QTreeWidgetItem(group, {QStringLiteral("%1 (%2)").arg(c.residentName, c.resident), c.title, c.when,
                                            c.detail, c.uid});
        group->setExpanded(group->childCount() <= 200);
    }
    m_changes->header()->resizeSections(QHeaderView::ResizeToContents);
}

void ScheduleImportDialog::fillProblems()
{
    m_problems->clear();
    const QIcon error = style()->standardIcon(QStyle::SP_MessageBoxCritical);
    const QIcon warning = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    for (const calendar::Problem &p : m_preview.problems) {
        auto *item = new QTreeWidgetItem(m_problems, {p.file, p.summary, p.date, p.uid, p.message});
        item->setIcon(0, p.isError() ? error : warning);
        item->setToolTip(4, p.text());
    }
    m_problems->header()->resizeSections(QHeaderView::ResizeToContents);
}

void ScheduleImportDialog::fillPeople()
{
    const musb::Home &home = m_document->home();
    fillMapping(m_people, m_peopleKeys, m_preview.unmatchedPeople, &ScheduleImportDialog::mapPerson, [&](const QString &key) {
        auto *combo = new QComboBox;
        combo->addItem(tr("— leave out —"), QString());
        combo->addItem(tr("Everyone"), kEveryone);
        for (const Resident &p : home.residents)
            combo->addItem(QStringLiteral("%1 (%2)").arg(qs(p.name), qs(p.id)), qs(p.id));
        const QStringList ids = m_mapping.residents.value(key);
        if (m_mapping.everyone.contains(key))
            combo->setCurrentIndex(1);
        else if (ids.size() == 1)
            combo->setCurrentIndex(std::max(0, combo->findData(ids.first())));
        else if (ids.size() > 1) {
            combo->addItem(ids.join(QStringLiteral(", ")), ids.join(u','));
            combo->setCurrentIndex(combo->count() - 1);
        }
        return combo;
    });
}

void ScheduleImportDialog::fillPlaces()
{
    const musb::Home &home = m_document->home();
    fillMapping(m_places, m_placeKeys, m_preview.unmatchedPlaces, &ScheduleImportDialog::mapPlace, [&](const QString &key) {
        auto *combo = new QComboBox;
        combo->addItem(tr("— no region —"), QString());
        for (const Region &r : home.regions)
            combo->addItem(r.name.empty() ? qs(r.id) : QStringLiteral("%1 (%2)").arg(qs(r.name), qs(r.id)), qs(r.id));
        combo->setCurrentIndex(std::max(0, combo->findData(m_mapping.regions.value(key))));
        return combo;
    });
}

void ScheduleImportDialog::fillMapping(QTableWidget *table, const QStringList &keys,
                                       const std::vector<calendar::Unmatched> &unmatched, MapKey map,
                                       const std::function<QComboBox *(const QString &key)> &choice)
{
    table->setRowCount(0);
    table->setRowCount(int(keys.size()));
    for (int row = 0; row < keys.size(); ++row) {
        const QString key = keys[row];
        setRow(table, row, key, findUnmatched(unmatched, key));
        QComboBox *combo = choice(key);
        // Rebuilding the table deletes this combo: map after its signal has returned.
        connect(combo, &QComboBox::activated, this, [this, map, key, combo](int) {
            const QString id = combo->currentData().toString();
            QTimer::singleShot(0, this, [this, map, key, id] { (this->*map)(key, id); });
        });
        table->setCellWidget(row, 3, combo);
    }
}

void ScheduleImportDialog::accept()
{
    if (!m_buttons->button(QDialogButtonBox::Ok)->isEnabled())
        return;
    m_document->undoStack()->push(new doc::ImportSchedules(
        m_document, m_preview.result, tr("Import schedules from %n file(s)", "", int(m_sources.size()))));
    QDialog::accept();
}

void ScheduleImportDialog::exportSchedules(QWidget *parent, const doc::HomeDocument &home, const QString &resident)
{
    QString filter;
    const QString ics = tr("iCalendar (*.ics)");
    const QString csv = tr("Spreadsheet (*.csv)");
    QString path = QFileDialog::getSaveFileName(parent, tr("Export schedules"), QStringLiteral("schedules.ics"),
                                                ics + QStringLiteral(";;") + csv, &filter);
    if (path.isEmpty())
        return;
    const bool asCsv = calendar::isCsvFileName(path) || (filter == csv && QFileInfo(path).suffix().isEmpty());
    if (asCsv && QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".csv");
    const QDate today = QDate::currentDate();
    const QByteArray bytes = asCsv ? calendar::writeCsv(home, resident)
                                   : calendar::writeICalendar(home, {resident, dateOf(today)});
    QSaveFile file(path);
    if (bytes.isEmpty() || !file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        QMessageBox::warning(parent, tr("Cannot export the schedules"),
                             bytes.isEmpty() ? tr("The home's time zone “%1” is not known.").arg(calendar::timeZoneOf(home))
                                             : tr("%1 cannot be written: %2").arg(path, file.errorString()));
}

} // namespace musb::ui
