#pragma once
// The paper's experiment (§3, SPEC §7) from the studio: the grid of N, deadlines, runs and
// strategies, run in the background with progress and Cancel, then Fig. 5 and Table 2, exportable
// as the CSV of `musb experiment --csv` and as a PNG.

#include "simulation/daysexperiment.h"
#include "simulation/experiment.h"

#include <QDialog>

#include <atomic>
#include <functional>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QThread;
class QTimeEdit;

namespace musb::ui {

class ExperimentChartWidget;

/// Edits ExperimentOptions (defaults: SPEC §7), runs the Experiment on a worker thread, shows it.
class ExperimentDialog final : public QDialog
{
    Q_OBJECT
public:
    /// pre: the home and date to experiment on (kept alive by the dialog).
    explicit ExperimentDialog(std::shared_ptr<const Precomputation> pre, QWidget *parent = nullptr);
    ~ExperimentDialog() override;

    QLineEdit *nsEdit() const { return m_ns; }
    QLineEdit *deadlinesEdit() const { return m_deadlines; }
    QSpinBox *runsBox() const { return m_runs; }
    QSpinBox *seedBox() const { return m_seed; }
    /// SPEC §15: the days in a home that learns (1: one day's grid), the world, staff sightings.
    QSpinBox *daysBox() const { return m_days; }
    QComboBox *worldBox() const { return m_world; }
    QSpinBox *staffBox() const { return m_staff; }
    std::shared_ptr<const DaysExperimentResult> daysResult() const { return m_daysResult; }
    QCheckBox *strategyBox(const QString &name) const;
    QPushButton *runButton() const { return m_runButton; }
    QPushButton *cancelButton() const { return m_cancelButton; }
    QProgressBar *progressBar() const { return m_progress; }
    QTableWidget *table() const { return m_table; }
    QLabel *statusLabel() const { return m_status; }

    bool isRunning() const { return m_thread != nullptr; }
    /// The last finished (or cancelled) experiment; null before.
    std::shared_ptr<const ExperimentResult> result() const { return m_result; }
    /// The options the fields describe; nullopt and *error when a field does not parse.
    std::optional<ExperimentOptions> options(QString *error) const;
    /// The simulations one day of this grid runs: strategies × N × deadlines × runs.
    static int gridRuns(const ExperimentOptions &grid);

    /// The CSV of `musb experiment --csv` (one row per run); false and *error on failure.
    bool exportCsv(const QString &path, QString *error = nullptr) const;
    /// Fig. 5 as `musb experiment --png` draws it.
    bool exportPng(const QString &path, QString *error = nullptr) const;

public slots:
    void start();
    void cancel();

signals:
    void experimentFinished();

protected:
    void reject() override;

private:
    void finished(std::shared_ptr<const ExperimentResult> result, const QString &error);
    void startDays(const ExperimentOptions &grid);
    /// A new run's cancel flag (m_cancel) as the run asks it, and its progress onto the bar.
    std::function<bool()> newCancelFlag();
    std::function<void(int, int)> progressToBar();
    void daysFinished(std::shared_ptr<const DaysExperimentResult> result, const QString &error);
    /// Table 2's rows, with the paper's figures where it has them.
    void fillTable(const std::vector<Table2Row> &rows);
    void setRunning(bool running);
    /// Before a run, the bar counts what the grid in the fields is about to run.
    void showGridCount();
    void chooseCsv();
    void choosePng();
    /// Asks for a file (title, suggested name, filter) and writes it with write; says so if that fails.
    void chooseAndExport(const QString &title, const QString &name, const QString &filter,
                         bool (ExperimentDialog::*write)(const QString &, QString *) const);

    std::shared_ptr<const Precomputation> m_pre;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    QThread *m_thread = nullptr;
    std::shared_ptr<const ExperimentResult> m_result;
    std::shared_ptr<const DaysExperimentResult> m_daysResult;

    QLineEdit *m_ns;
    QLineEdit *m_deadlines;
    QSpinBox *m_runs;
    QSpinBox *m_seed;
    QSpinBox *m_days;
    QComboBox *m_world;
    QSpinBox *m_staff;
    QTimeEdit *m_at;
    QComboBox *m_from;
    std::vector<QCheckBox *> m_strategies;
    QPushButton *m_runButton;
    QPushButton *m_cancelButton;
    QPushButton *m_csvButton;
    QPushButton *m_pngButton;
    QProgressBar *m_progress;
    QLabel *m_status;
    ExperimentChartWidget *m_chart;
    QTableWidget *m_table;
};

} // namespace musb::ui
