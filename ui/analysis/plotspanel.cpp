#include "plotspanel.h"

#include "document/issuetranslation.h"
#include "rendering/analysisplots.h"
#include "timeplotwidget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QResizeEvent>
#include <QSplitter>
#include <QVBoxLayout>

namespace musb::ui {

PlotsPanel::PlotsPanel(QWidget *parent)
    : QWidget(parent)
    , m_chooser(new QComboBox(this))
    , m_status(new QLabel(this))
    , m_weights(new TimePlotWidget(this))
    , m_priority(new TimePlotWidget(this))
    , m_splitter(new QSplitter(Qt::Vertical, this))
{
    auto *top = new QHBoxLayout;
    auto *label = new QLabel(tr("&Weights of:"), this);
    label->setBuddy(m_chooser);
    m_chooser->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_chooser->setToolTip(tr("Whose likelihood weights (Eq. 10–11) the upper plot shows"));
    top->addWidget(label);
    top->addWidget(m_chooser);
    top->addSpacing(12);
    top->addWidget(m_status, 1);
    m_weights->setToolTip(tr("The weights w_k(t) of Eq. 10–11: schedule w_s, last seen w_lkr, learned w_l, environment w_env"));
    m_priority->setToolTip(tr("The priorities π_p(t) of Eq. 15–16"));
    m_splitter->addWidget(m_weights);
    m_splitter->addWidget(m_priority);
    m_splitter->setChildrenCollapsible(false);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(m_splitter, 1);

    connect(m_chooser, &QComboBox::currentIndexChanged, this, [this] { updateWeights(); });
    connect(m_weights, &TimePlotWidget::timeRequested, this, &PlotsPanel::timeRequested);
    connect(m_priority, &TimePlotWidget::timeRequested, this, &PlotsPanel::timeRequested);
    setSnapshot(nullptr);
}

// A wide, low dock (the bottom one) shows the plots side by side, a tall one above each other.
void PlotsPanel::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    const QSize size = event->size();
    const bool wide = size.width() >= 2 * m_weights->minimumSizeHint().width() + 16 && size.width() > size.height() * 3 / 2;
    m_splitter->setOrientation(wide ? Qt::Horizontal : Qt::Vertical);
}

void PlotsPanel::setSnapshot(const SnapshotPtr &snapshot)
{
    m_snapshot = snapshot;
    // Behind another tab of a shown window the plots wait: computing them for every edit cost
    // the preview a few milliseconds between the plan and the screen.
    m_stale = window()->isVisible() && !isVisible();
    if (m_stale)
        return;
    fillChooser();
    updateWeights();
    updatePriority();
}

void PlotsPanel::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (m_stale)
        setSnapshot(m_snapshot);
}

void PlotsPanel::setTime(Seconds t)
{
    m_weights->setCursor(t);
    m_priority->setCursor(t);
}

void PlotsPanel::fillChooser()
{
    // Keep the chosen resident across snapshots while they stay in the query.
    const QString chosen = m_chooser->currentData().toString();
    const QSignalBlocker block(m_chooser);
    m_chooser->clear();
    if (!m_snapshot || !m_snapshot->pre)
        return;
    const Home &home = m_snapshot->pre->home();
    for (const std::string &id : m_snapshot->query.find) {
        const Resident *r = home.findResident(id);
        if (!r)
            continue;
        m_chooser->addItem(QString::fromStdString(r->name.empty() ? r->id : r->name), QString::fromStdString(id));
    }
    m_chooser->setCurrentIndex(qMax(0, m_chooser->findData(chosen)));
}

void PlotsPanel::updateWeights()
{
    doc::TimePlot plot;
    plot.setTitle(tr("Weights of the likelihoods (Eq. 10–11)"));
    plot.setValueLabel(tr("weight"));
    const int index = m_chooser->currentIndex();
    if (m_snapshot && m_snapshot->pre && index >= 0) {
        const Query &q = m_snapshot->query;
        const int resident = m_snapshot->pre->home().residentIndex(m_chooser->currentData().toString().toStdString());
        if (resident >= 0 && q.deadline > q.start && !m_snapshot->pre->isAbsent(resident))
            plot = doc::weightsPlot(*m_snapshot->pre, resident, q, kWeightsStep);
    } else {
        plot.setMessage(tr("Choose residents to find: their weights appear here."));
    }
    if (m_snapshot)
        plot.setTimeRange(m_snapshot->query.start, m_snapshot->query.deadline);
    m_weights->setPlot(std::move(plot));
}

void PlotsPanel::updatePriority()
{
    doc::TimePlot plot;
    plot.setTitle(tr("Priorities of the residents to find (Eq. 15–16); dotted: not available"));
    plot.setValueLabel(tr("priority"));
    if (m_snapshot && m_snapshot->hasPlan()) {
        plot = doc::priorityPlot(*m_snapshot->plan, m_snapshot->pre->home());
        m_status->setText(tr("Plan from %1 to %2")
                              .arg(doc::TimePlot::clockText(m_snapshot->query.start),
                                   doc::TimePlot::clockText(m_snapshot->query.deadline)));
    } else {
        const bool failed = m_snapshot && !m_snapshot->issues.empty();
        const auto why = [&] {
            const Issue &issue = m_snapshot->issues.front();
            return m_snapshot->pre ? doc::issueLine(issue, m_snapshot->pre->home()) : QString::fromStdString(issue.message);
        };
        plot.setMessage(failed ? tr("No plan: %1").arg(why())
                               : tr("No plan yet."));
        if (m_snapshot)
            plot.setTimeRange(m_snapshot->query.start, m_snapshot->query.deadline);
        m_status->setText(failed ? tr("No plan") : QString());
    }
    m_priority->setPlot(std::move(plot));
}

} // namespace musb::ui
