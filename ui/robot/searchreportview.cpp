#include "searchreportview.h"

#include "localeformat.h"

#include "document/qtstring.h"
#include "model/home.h"

#include <QHeaderView>

namespace musb::ui {

namespace {

enum Column { ResidentColumn, ResultColumn, RoomColumn, TimeColumn };

} // namespace

SearchReportView::SearchReportView(QWidget *parent)
    : QTreeWidget(parent)
{
    setObjectName(QStringLiteral("robotReport"));
    setColumnCount(4);
    setHeaderLabels({tr("Resident"), tr("Result"), tr("Where"), tr("When")});
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    setSelectionMode(QAbstractItemView::NoSelection);
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    header()->setSectionResizeMode(RoomColumn, QHeaderView::Stretch); // a long room name elides, the time stays
}

void SearchReportView::startSearch(const Home &home, const std::vector<std::string> &find)
{
    m_home = &home;
    clear();
    for (const std::string &id : find) {
        const Resident *r = home.findResident(id);
        auto *item = new QTreeWidgetItem(this);
        item->setText(ResidentColumn, r && !r->name.empty() ? qs(r->name) : qs(id));
        item->setData(ResidentColumn, Qt::UserRole, qs(id));
        item->setToolTip(ResidentColumn, qs(id));
        item->setText(ResultColumn, tr("searching…"));
        item->setForeground(ResultColumn, palette().color(QPalette::PlaceholderText));
    }
}

QTreeWidgetItem *SearchReportView::rowOf(const QString &resident) const
{
    for (int i = 0; i < topLevelItemCount(); ++i)
        if (topLevelItem(i)->data(ResidentColumn, Qt::UserRole).toString() == resident)
            return topLevelItem(i);
    return nullptr;
}

QString SearchReportView::regionName(const std::string &id) const
{
    const Region *r = m_home ? m_home->findRegion(id) : nullptr;
    return r && !r->name.empty() ? qs(r->name) : qs(id);
}

void SearchReportView::markFound(const QString &resident, const QString &region, Seconds time)
{
    QTreeWidgetItem *item = rowOf(resident);
    if (!item)
        return;
    item->setText(ResultColumn, tr("found"));
    item->setForeground(ResultColumn, QColor(0x1b, 0x7a, 0x2e));
    item->setText(RoomColumn, regionName(region.toStdString()));
    item->setText(TimeColumn, localeformat::timeOfDay(time));
    QFont bold = item->font(ResultColumn);
    bold.setBold(true);
    item->setFont(ResultColumn, bold);
}

void SearchReportView::showReport(const robot::SearchSession::Report &report)
{
    for (const robot::SearchSession::Found &f : report.found)
        markFound(qs(f.resident), qs(f.region), f.time);
    for (const std::string &id : report.notFound) {
        QTreeWidgetItem *item = rowOf(qs(id));
        if (!item)
            continue;
        item->setText(ResultColumn, tr("NOT FOUND"));
        item->setForeground(ResultColumn, QColor(0xb0, 0x1c, 0x1c));
        item->setText(RoomColumn, tr("staff to look"));
        item->setText(TimeColumn, QString());
        QFont bold = item->font(ResultColumn);
        bold.setBold(true);
        item->setFont(ResultColumn, bold);
    }
}

QStringList SearchReportView::rows() const
{
    QStringList out;
    for (int i = 0; i < topLevelItemCount(); ++i) {
        const QTreeWidgetItem *item = topLevelItem(i);
        out << QStringList{item->text(0), item->text(1), item->text(2), item->text(3)}.join(QStringLiteral(" | "));
    }
    return out;
}

} // namespace musb::ui
