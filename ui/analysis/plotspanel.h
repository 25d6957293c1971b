#pragma once
// The preview's plots (the paper's Fig. 2): the weights w_k(t) of a chosen resident and the
// priorities π_p(t) of the query's residents, with a cursor at the scrubbed time.

#include "preview/previewsnapshot.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QSplitter;

namespace musb::ui {

class TimePlotWidget;

/// Two time plots over the query's window and a chooser of whose weights to show.
class PlotsPanel final : public QWidget
{
    Q_OBJECT
public:
    explicit PlotsPanel(QWidget *parent = nullptr);

    QComboBox *residentChooser() const { return m_chooser; }
    TimePlotWidget *weightsWidget() const { return m_weights; }
    TimePlotWidget *priorityWidget() const { return m_priority; }
    /// Seconds between the weights' samples (30: the schedule analyzer's grid).
    static constexpr Seconds kWeightsStep = 30;
    /// The height the plots' dock opens with: both plots readable, side by side in a wide dock.
    static constexpr int kReadableHeight = 290;

public slots:
    void setSnapshot(const musb::ui::SnapshotPtr &snapshot);
    void setTime(musb::Seconds t);

signals:
    /// The user clicked a time in one of the plots.
    void timeRequested(musb::Seconds t);

protected:
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void fillChooser();
    void updateWeights();
    void updatePriority();

    SnapshotPtr m_snapshot;
    bool m_stale = false; ///< a snapshot came while hidden: drawn when shown, not for every edit
    QComboBox *m_chooser;
    QLabel *m_status;
    TimePlotWidget *m_weights;
    TimePlotWidget *m_priority;
    QSplitter *m_splitter;
};

} // namespace musb::ui
