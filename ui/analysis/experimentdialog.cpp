#include "experimentdialog.h"
#include "document/issuetranslation.h"

#include "planning/plannerregistry.h"
#include "localeformat.h"

#include "rendering/dayschart.h"
#include "rendering/experimentchart.h"
#include "experimentchartwidget.h"
#include "workerthread.h"
#include "model/error.h"
#include "model/floor.h"
#include "planning/planner.h"
#include "planning/searchplanner.h"
#include "simulation/strategy.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QTimeEdit>
#include <QVBoxLayout>

#include <cmath>

namespace musb::ui {

namespace {

/// "5, 10,15" → {5, 10, 15}; nullopt if any item is not a whole number.
std::optional<std::vector<int>> parseList(const QString &text)
{
    std::vector<int> values;
    for (const QString &item : text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int v = item.toInt(&ok);
        if (!ok)
            return std::nullopt;
        values.push_back(v);
    }
    if (values.empty())
        return std::nullopt;
    return values;
}

QString listText(const std::vector<int> &values)
{
    QStringList items;
    for (int v : values)
        items << QString::number(v);
    return items.join(QStringLiteral(", "));
}

QTableWidgetItem *cell(const QString &text, bool number = true)
{
    auto *item = new QTableWidgetItem(text);
    item->setTextAlignment((number ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    return item;
}

/// An InputError's issues, one after the other.
QString issuesText(const InputError &e, const Home &home, QChar separator)
{
    QStringList lines;
    for (const Issue &issue : e.issues())
        lines << doc::issueLine(issue, home);
    return lines.join(separator);
}

QString decimal(double v, int decimals) { return std::isfinite(v) ? localeformat::number(v, decimals) : QStringLiteral("–"); }

} // namespace

ExperimentDialog::ExperimentDialog(std::shared_ptr<const Precomputation> pre, QWidget *parent)
    : QDialog(parent)
    , m_pre(std::move(pre))
    , m_ns(new QLineEdit(this))
    , m_deadlines(new QLineEdit(this))
    , m_runs(new QSpinBox(this))
    , m_seed(new QSpinBox(this))
    , m_days(new QSpinBox(this))
    , m_world(new QComboBox(this))
    , m_staff(new QSpinBox(this))
    , m_at(new QTimeEdit(this))
    , m_from(new QComboBox(this))
    , m_runButton(new QPushButton(tr("&Run"), this))
    , m_cancelButton(new QPushButton(tr("&Cancel run"), this))
    , m_csvButton(new QPushButton(tr("Export C&SV…"), this))
    , m_pngButton(new QPushButton(tr("Export &PNG…"), this))
    , m_progress(new QProgressBar(this))
    , m_status(new QLabel(this))
    , m_chart(new ExperimentChartWidget(this))
    , m_table(new QTableWidget(this))
{
    setWindowTitle(tr("Experiment: M-USB against the simple strategies"));
    const ExperimentOptions defaults; // SPEC §7
    m_ns->setText(listText(defaults.ns));
    m_ns->setToolTip(tr("How many residents each query asks for, e.g. 5, 10, 15"));
    m_deadlines->setText(listText(defaults.deadlinesMin));
    m_deadlines->setToolTip(tr("Minutes after the start, e.g. 10, 20, 30, 45, 60, 90, 120"));
    // The paper's deadlines whole, not scrolled to their end, whatever the labels beside take.
    for (QLineEdit *list : {m_ns, m_deadlines})
        list->setMinimumWidth(list->fontMetrics().horizontalAdvance(list->text() + QStringLiteral("  ")) + 12);
    m_runs->setRange(1, 1000);
    m_runs->setValue(defaults.runs);
    m_seed->setRange(0, 1'000'000'000);
    m_seed->setValue(int(defaults.seed));
    m_days->setRange(1, 366);
    m_days->setValue(1);
    m_days->setToolTip(tr("Run the grid on this many days from the preview's date in a home that learns each night; "
                          "the planner that learns also runs without learning, on the same draws"));
    m_world->addItem(tr("The paper's"), QStringLiteral("paper"));
    m_world->addItem(tr("With habits"), QStringLiteral("habits"));
    m_world->setToolTip(tr("With habits, each resident keeps 1–3 habits that no schedule says"));
    m_staff->setRange(0, 100);
    m_staff->setToolTip(tr("Staff sightings of true positions in the hour before each search"));
    m_at->setDisplayFormat(localeformat::timeEditFormat());
    m_at->setTime(QTime(0, 0).addSecs(int(defaults.at)));
    const Home &home = m_pre->home();
    for (const Region &r : home.regions)
        m_from->addItem(QString::fromStdString(r.name.empty() ? r.id : r.name), QString::fromStdString(r.id));
    m_from->setCurrentIndex(qMax(0, m_from->findData(QString::fromStdString(home.robotStartRegion))));

    auto *strategies = new QVBoxLayout;
    for (const std::string &name : planners::names()) {
        auto *box = new QCheckBox(QString::fromStdString(name), this);
        box->setObjectName(QString::fromStdString(name));
        // The paper's comparison (`musb experiment`'s default) and the planner the studio plans with.
        box->setChecked(name == planners::defaultPlanner().name
                        || std::find(defaults.strategies.begin(), defaults.strategies.end(), name) != defaults.strategies.end());
        strategies->addWidget(box);
        m_strategies.push_back(box);
    }
    auto *settings = new QGroupBox(tr("Grid"), this);
    auto *form = new QFormLayout(settings);
    form->addRow(tr("Residents &N:"), m_ns);
    form->addRow(tr("&Deadlines (min):"), m_deadlines);
    form->addRow(tr("R&uns per cell:"), m_runs);
    form->addRow(tr("Strategies:"), strategies);
    form->addRow(tr("Start &at:"), m_at);
    form->addRow(tr("Robot &from:"), m_from);
    form->addRow(tr("S&eed:"), m_seed);
    form->addRow(tr("Da&ys:"), m_days);
    form->addRow(tr("&World:"), m_world);
    form->addRow(tr("S&taff sightings:"), m_staff);
    auto *left = new QVBoxLayout;
    left->addWidget(settings);
    left->addWidget(m_runButton);
    left->addWidget(m_cancelButton);
    left->addStretch(1);
    left->addWidget(m_csvButton);
    left->addWidget(m_pngButton);

    m_table->setColumnCount(7);
    m_table->setHorizontalHeaderLabels({tr("Strategy"), tr("N"), tr("Mean search time\nper found (min)"),
                                        tr("Visited regions\nper run"), tr("Success rate"), tr("Paper:\ntime (min)"),
                                        tr("Paper:\nregions")});
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setAlternatingRowColors(true);
    m_table->setToolTip(tr("Table 2: over all deadlines' runs of each strategy and N"));
    auto *results = new QSplitter(Qt::Vertical, this);
    results->addWidget(m_chart);
    results->addWidget(m_table);
    results->setStretchFactor(0, 3);
    results->setStretchFactor(1, 2);
    results->setChildrenCollapsible(false);

    auto *top = new QHBoxLayout;
    top->addLayout(left);
    top->addWidget(results, 1);
    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_progress, 1);
    bottom->addWidget(m_status, 2);
    auto *close = new QPushButton(tr("Close"), this);
    bottom->addWidget(close);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addLayout(bottom);
    m_status->setWordWrap(true);
    m_progress->setFormat(tr("%v of %m runs"));
    m_progress->setValue(0);

    connect(m_runButton, &QPushButton::clicked, this, &ExperimentDialog::start);
    connect(m_cancelButton, &QPushButton::clicked, this, &ExperimentDialog::cancel);
    connect(m_csvButton, &QPushButton::clicked, this, &ExperimentDialog::chooseCsv);
    connect(m_pngButton, &QPushButton::clicked, this, &ExperimentDialog::choosePng);
    connect(close, &QPushButton::clicked, this, &ExperimentDialog::reject);
    m_runButton->setDefault(true);
    setRunning(false);
    // The bar shows the count of the grid about to run, and follows the fields (it said "0 of 100
    // runs", its default range, before a run of thousands).
    connect(m_ns, &QLineEdit::textChanged, this, &ExperimentDialog::showGridCount);
    connect(m_deadlines, &QLineEdit::textChanged, this, &ExperimentDialog::showGridCount);
    connect(m_runs, &QSpinBox::valueChanged, this, &ExperimentDialog::showGridCount);
    connect(m_days, &QSpinBox::valueChanged, this, &ExperimentDialog::showGridCount);
    for (QCheckBox *box : m_strategies)
        connect(box, &QCheckBox::toggled, this, &ExperimentDialog::showGridCount);
    showGridCount();
    resize(1200, 760);
}

ExperimentDialog::~ExperimentDialog()
{
    if (m_thread) {
        m_cancel->store(true);
        m_thread->wait(); // the runs under way finish (tens of ms each); the rest are skipped
        delete m_thread;
    }
}

QCheckBox *ExperimentDialog::strategyBox(const QString &name) const
{
    for (QCheckBox *box : m_strategies)
        if (box->objectName() == name)
            return box;
    return nullptr;
}

std::optional<ExperimentOptions> ExperimentDialog::options(QString *error) const
{
    ExperimentOptions o;
    const std::optional<std::vector<int>> ns = parseList(m_ns->text());
    const std::optional<std::vector<int>> deadlines = parseList(m_deadlines->text());
    QStringList faults;
    if (!ns)
        faults << tr("N: give whole numbers separated by commas, e.g. 5, 10, 15.");
    if (!deadlines)
        faults << tr("Deadlines: give minutes separated by commas, e.g. 10, 20, 30.");
    o.strategies.clear();
    for (QCheckBox *box : m_strategies)
        if (box->isChecked())
            o.strategies.push_back(box->objectName().toStdString());
    if (o.strategies.empty())
        faults << tr("Choose at least one strategy.");
    if (!faults.isEmpty()) {
        if (error)
            *error = faults.join(QLatin1Char(' '));
        return std::nullopt;
    }
    o.ns = *ns;
    o.deadlinesMin = *deadlines;
    o.runs = m_runs->value();
    o.seed = static_cast<std::uint64_t>(m_seed->value());
    o.at = m_at->time().msecsSinceStartOfDay() / 1000.0;
    o.from = m_pre->floor().indexOf(m_from->currentData().toString().toStdString());
    o.simulation = SimulationOptions::forHome(m_pre->home());
    o.simulation.residents.habits = m_world->currentData().toString() == u"habits";
    o.simulation.staffSightings = m_staff->value();
    return o;
}

void ExperimentDialog::start()
{
    if (m_thread)
        return;
    QString error;
    std::optional<ExperimentOptions> o = options(&error);
    if (!o) {
        m_status->setText(error);
        return;
    }
    if (m_days->value() > 1) {
        startDays(*o);
        return;
    }
    o->cancelled = newCancelFlag();
    o->progress = progressToBar();
    std::shared_ptr<Experiment> experiment;
    try {
        experiment = std::make_shared<Experiment>(*m_pre, *o); // checks the grid before the thread starts
    } catch (const InputError &e) {
        m_status->setText(issuesText(e, m_pre->home(), QLatin1Char('\n')));
        return;
    }
    struct Outcome final
    {
        std::shared_ptr<const ExperimentResult> result;
        QString error;
    };
    auto outcome = std::make_shared<Outcome>();
    const std::shared_ptr<const Precomputation> pre = m_pre; // kept alive for the worker
    QThread *thread = workerThread(
        this, &m_thread,
        [outcome, experiment, pre] {
            try {
                outcome->result = std::make_shared<ExperimentResult>(experiment->run());
            } catch (const std::exception &e) {
                outcome->error = QString::fromUtf8(e.what());
            }
        },
        [this, outcome] { finished(outcome->result, outcome->error); });
    const int total = gridRuns(*o);
    m_progress->setFormat(tr("%v of %m runs"));
    m_progress->setRange(0, total);
    m_progress->setValue(0);
    m_status->setText(tr("Running %n simulation(s)…", nullptr, total));
    setRunning(true);
    thread->start();
}

std::function<bool()> ExperimentDialog::newCancelFlag()
{
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    return [flag = m_cancel] { return flag->load(); };
}

std::function<void(int, int)> ExperimentDialog::progressToBar()
{
    // Called from the worker: the bar is set on the GUI thread.
    return [this](int done, int total) {
        QMetaObject::invokeMethod(
            this,
            [this, done, total] {
                m_progress->setRange(0, total);
                m_progress->setValue(done);
            },
            Qt::QueuedConnection);
    };
}

void ExperimentDialog::startDays(const ExperimentOptions &grid)
{
    DaysExperimentOptions o;
    o.grid = grid;
    o.first = m_pre->date();
    o.days = m_days->value();
    o.learners.clear();
    if (std::find(grid.strategies.begin(), grid.strategies.end(), planners::defaultPlanner().name) != grid.strategies.end())
        o.learners.push_back(std::string(planners::defaultPlanner().name));
    o.cancelled = newCancelFlag();
    o.progress = progressToBar();
    struct Outcome final
    {
        std::shared_ptr<const DaysExperimentResult> result;
        QString error;
    };
    auto outcome = std::make_shared<Outcome>();
    const std::shared_ptr<const Precomputation> pre = m_pre; // its home, kept alive for the worker
    QThread *thread = workerThread(
        this, &m_thread,
        [outcome, o, pre] {
            try {
                outcome->result = std::make_shared<DaysExperimentResult>(runDays(pre->home(), o));
            } catch (const InputError &e) {
                outcome->error = issuesText(e, pre->home(), QLatin1Char(' '));
            } catch (const std::exception &e) {
                outcome->error = QString::fromUtf8(e.what());
            }
        },
        [this, outcome] { daysFinished(outcome->result, outcome->error); });
    m_progress->setFormat(tr("%v of %m days"));
    m_progress->setRange(0, o.days);
    m_progress->setValue(0);
    m_status->setText(tr("Running %n day(s), each night learning what the robot saw…", nullptr, o.days));
    setRunning(true);
    thread->start();
}

void ExperimentDialog::daysFinished(std::shared_ptr<const DaysExperimentResult> result, const QString &error)
{
    setRunning(false);
    if (!result) {
        m_status->setText(tr("The experiment failed: %1").arg(error));
        return;
    }
    m_daysResult = std::move(result);
    m_result.reset();
    m_chart->setDays(m_daysResult);
    // The table: the last day's rows, with and without learning.
    fillTable(m_daysResult->days.empty() ? std::vector<Table2Row>() : m_daysResult->days.back().rows);
    m_csvButton->setEnabled(false); // a CSV is one day's runs
    m_pngButton->setEnabled(!m_daysResult->days.empty());
    m_status->setText(m_daysResult->cancelled
                          ? tr("Cancelled after %n day(s): the chart shows those.", nullptr, int(m_daysResult->days.size()))
                          : tr("%n day(s) in %1 s; the table shows the last day.", nullptr, int(m_daysResult->days.size()))
                                .arg(localeformat::number(m_daysResult->seconds, 1)));
    emit experimentFinished();
}

void ExperimentDialog::cancel()
{
    if (!m_thread)
        return;
    m_cancel->store(true);
    m_status->setText(tr("Cancelling…"));
    m_cancelButton->setEnabled(false);
}

void ExperimentDialog::reject()
{
    cancel();
    QDialog::reject();
}

void ExperimentDialog::finished(std::shared_ptr<const ExperimentResult> result, const QString &error)
{
    setRunning(false);
    if (!result) {
        m_status->setText(tr("The experiment failed: %1").arg(error));
        return;
    }
    m_result = std::move(result);
    m_daysResult.reset();
    m_chart->setResult(m_result);
    fillTable(m_result->table2);
    m_csvButton->setEnabled(true);
    m_pngButton->setEnabled(!m_result->cells.empty());
    m_status->setText(m_result->cancelled
                          ? tr("Cancelled after %n run(s): the chart and table show those.", nullptr, int(m_result->runs.size()))
                          : tr("%n run(s) in %1 s; %2 plans, %3 ms each on average.", nullptr, int(m_result->runs.size()))
                                .arg(localeformat::number(m_result->seconds, 1))
                                .arg(m_result->plans)
                                .arg(localeformat::number(m_result->meanPlanMs, 2)));
    emit experimentFinished();
}

void ExperimentDialog::fillTable(const std::vector<Table2Row> &rows)
{
    m_table->setRowCount(int(rows.size()));
    for (int i = 0; i < int(rows.size()); ++i) {
        const Table2Row &t = rows[size_t(i)];
        m_table->setItem(i, 0, cell(QString::fromStdString(t.strategy), false));
        m_table->setItem(i, 1, cell(QString::number(t.n)));
        m_table->setItem(i, 2, cell(decimal(t.meanSearchTimeMin, 1)));
        m_table->setItem(i, 3, cell(decimal(t.visitedRegions, 1)));
        m_table->setItem(i, 4, cell(QStringLiteral("%1 %").arg(decimal(100 * t.successRate, 0))));
        const PaperTable2Row *paper = paperTable2Row(t.strategy);
        const int column = PaperTable2Row::column(t.n);
        const bool known = paper && column >= 0;
        m_table->setItem(i, 5, cell(known ? localeformat::number(paper->timeMin[column], 1) : QStringLiteral("–")));
        m_table->setItem(i, 6, cell(known ? QString::number(paper->regions[column]) : QStringLiteral("–")));
        const QColor colour = doc::ExperimentChart::strategyColour(t.strategy);
        m_table->item(i, 0)->setForeground(colour.darker(120));
    }
}

int ExperimentDialog::gridRuns(const ExperimentOptions &grid)
{
    return int(grid.strategies.size() * grid.ns.size() * grid.deadlinesMin.size()) * grid.runs;
}

void ExperimentDialog::showGridCount()
{
    if (m_thread)
        return;
    const std::optional<ExperimentOptions> o = options(nullptr);
    m_progress->setValue(0);
    if (!o) {
        m_progress->setRange(0, 1);
        m_progress->setFormat(tr("the grid's fields are not complete"));
    } else if (m_days->value() > 1) {
        m_progress->setRange(0, m_days->value());
        m_progress->setFormat(tr("%v of %m days, %n run(s) a day", nullptr, gridRuns(*o)));
    } else {
        m_progress->setRange(0, gridRuns(*o));
        m_progress->setFormat(tr("%v of %m runs"));
    }
}

void ExperimentDialog::setRunning(bool running)
{
    m_runButton->setEnabled(!running);
    m_cancelButton->setEnabled(running);
    m_csvButton->setEnabled(!running && m_result);
    m_pngButton->setEnabled(!running && m_result && !m_result->cells.empty());
    for (QWidget *w : std::initializer_list<QWidget *>{m_ns, m_deadlines, m_runs, m_seed, m_at, m_from, m_days, m_world, m_staff})
        w->setEnabled(!running);
    for (QCheckBox *box : m_strategies)
        box->setEnabled(!running);
}

bool ExperimentDialog::exportCsv(const QString &path, QString *error) const
{
    if (!m_result) {
        if (error)
            *error = tr("no experiment yet");
        return false;
    }
    QSaveFile file(path);
    const QByteArray csv = QByteArray::fromStdString(m_result->csv());
    if (file.open(QIODevice::WriteOnly) && file.write(csv) == csv.size() && file.commit())
        return true;
    if (error)
        *error = file.errorString();
    return false;
}

bool ExperimentDialog::exportPng(const QString &path, QString *error) const
{
    if (!m_result && !m_daysResult) {
        if (error)
            *error = tr("no experiment yet");
        return false;
    }
    if (m_daysResult && !m_result)
        return doc::DaysChart(*m_daysResult).writePng(path, error);
    return doc::ExperimentChart(*m_result).writePng(path, error);
}

void ExperimentDialog::chooseCsv()
{
    chooseAndExport(tr("Export the runs as CSV"), QStringLiteral("experiment.csv"), tr("CSV files (*.csv)"),
                    &ExperimentDialog::exportCsv);
}

void ExperimentDialog::choosePng()
{
    chooseAndExport(tr("Export the chart as PNG"), QStringLiteral("experiment.png"), tr("PNG images (*.png)"),
                    &ExperimentDialog::exportPng);
}

void ExperimentDialog::chooseAndExport(const QString &title, const QString &name, const QString &filter,
                                       bool (ExperimentDialog::*write)(const QString &, QString *) const)
{
    const QString path = QFileDialog::getSaveFileName(this, title, name, filter);
    QString error;
    if (!path.isEmpty() && !(this->*write)(path, &error))
        m_status->setText(tr("Could not write %1: %2").arg(path, error));
}

} // namespace musb::ui
