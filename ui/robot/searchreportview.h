#pragma once
// Who was found, where and when, and who was not (SPEC §11): one row per queried resident, in the
// query's order, updated live during the search and final at its end, for the staff to read.

#include "robotlink/searchsession.h"

#include <QTreeWidget>

namespace musb::ui {

/// The search's outcome as a list: resident, result, room, time.
class SearchReportView final : public QTreeWidget
{
    Q_OBJECT
public:
    explicit SearchReportView(QWidget *parent = nullptr);

    /// A new search: every queried resident "searching…". home must outlive the view's rows.
    void startSearch(const Home &home, const std::vector<std::string> &find);
    void markFound(const QString &resident, const QString &region, Seconds time);
    /// The end: the found with where and when, the rest marked for the staff.
    void showReport(const robot::SearchSession::Report &report);

    /// The row's texts, for tests and the clipboard: "Alice B. | found | Garden | 14:12:30".
    QStringList rows() const;

private:
    QTreeWidgetItem *rowOf(const QString &resident) const;
    QString regionName(const std::string &id) const;

    const Home *m_home = nullptr;
};

} // namespace musb::ui
