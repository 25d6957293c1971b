#include "problemspanel.h"
#include "localeformat.h"

#include "canvas/shownlevel.h"

#include "canvas/floorscene.h"
#include "document/issuetranslation.h"
#include "editing/editordocument.h"

#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace musb::ui {

ProblemsPanel::ProblemsPanel(doc::EditorDocument *document, FloorScene *scene, QWidget *parent)
    : QWidget(parent)
    , m_doc(document)
    , m_scene(scene)
    , m_list(new QTreeWidget)
    , m_summary(new QLabel)
{
    m_list->setColumnCount(3);
    m_list->setHeaderLabels({tr("Severity"), tr("Feature"), tr("Problem")});
    m_list->setRootIsDecorated(false);
    m_list->setAlternatingRowColors(true);
    m_list->header()->setSectionResizeMode(2, QHeaderView::Stretch);
    // Long messages wrap onto more lines (and show whole as tooltips) instead of being cut.
    m_list->setWordWrap(true);
    m_list->setUniformRowHeights(false);
    m_list->setTextElideMode(Qt::ElideNone);
    m_list->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_list->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    connect(m_list->header(), &QHeaderView::sectionResized, m_list, [this] { m_list->doItemsLayout(); });
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_summary);
    layout->addWidget(m_list);

    m_timer.setSingleShot(true);
    m_timer.setInterval(120);
    connect(&m_timer, &QTimer::timeout, this, &ProblemsPanel::validateNow);
    connect(m_doc, &doc::EditorDocument::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::Reset)
            validateNow();
        else
            m_timer.start();
    });
    connect(m_list, &QTreeWidget::itemClicked, this,
            [this](QTreeWidgetItem *item) { emit featureActivated(item->data(1, Qt::UserRole).toString()); });
    validateNow();
}

QString ProblemsPanel::featureLabel(const musb::Home &home, const std::string &feature)
{
    if (const musb::Connector *c = home.findConnector(feature)) {
        const QString id = QString::fromStdString(feature);
        const QString name = QString::fromStdString(c->name.empty() ? c->id : c->name);
        return c->isLift() ? tr("%1 (lift %2)").arg(name, id) : tr("%1 (stairs %2)").arg(name, id);
    }
    const QString id = doc::featureName(home, feature); // the name on the floor; the id in its tooltip
    if (!home.isMultiLevel())
        return id;
    if (const musb::Region *r = home.findRegion(feature))
        return tr("%1, %2").arg(id, QString::fromStdString(home.levelName(levelOf(home, r->level))));
    for (const musb::Doorway &d : home.doorways)
        if (d.id == feature)
            return tr("%1, %2").arg(id, QString::fromStdString(home.levelName(levelOf(home, d.level))));
    return id;
}

void ProblemsPanel::validateNow()
{
    m_timer.stop();
    m_issues = m_doc->validate(&m_ms);
    m_scene->setIssues(m_issues);
    emit validated(m_issues);
    m_list->setUpdatesEnabled(false);
    m_list->clear();
    int errors = 0;
    QList<QTreeWidgetItem *> items;
    for (const musb::Issue &issue : m_issues) {
        auto *item = new QTreeWidgetItem;
        const bool error = issue.isError();
        errors += error ? 1 : 0;
        item->setText(0, error ? tr("error") : tr("warning"));
        item->setIcon(0, QIcon(error ? QStringLiteral(":/icons/error.svg") : QStringLiteral(":/icons/warning.svg")));
        item->setText(1, featureLabel(m_doc->home(), issue.feature));
        item->setData(1, Qt::UserRole, QString::fromStdString(issue.feature));
        item->setText(2, doc::issueText(issue, m_doc->home()));
        item->setToolTip(1, QString::fromStdString(issue.feature));
        item->setToolTip(2, item->text(2));
        items << item;
    }
    m_list->addTopLevelItems(items);
    m_list->setUpdatesEnabled(true);
    const int warnings = static_cast<int>(m_issues.size()) - errors;
    m_summary->setText(m_issues.empty() ? tr("No problems (checked in %1 ms).").arg(localeformat::number(m_ms, 1))
                                        : tr("%n error(s), ", nullptr, errors) + tr("%n warning(s)", nullptr, warnings)
                                              + tr(" (checked in %1 ms)").arg(localeformat::number(m_ms, 1)));
}

} // namespace musb::ui
