#include "studiosession.h"

#include <QSettings>
#include <QStringList>

namespace musb::ui {

namespace {
const QString kSourceKind = QStringLiteral("session/sourceKind");
const QString kSource = QStringLiteral("session/source");
const QString kSearch = QStringLiteral("session/search");
} // namespace

void StudioSession::rememberFile(const QString &path)
{
    QSettings settings;
    settings.setValue(kSourceKind, QStringLiteral("file"));
    settings.setValue(kSource, path);
}

void StudioSession::rememberDatabase(const QString &location)
{
    QSettings settings;
    settings.setValue(kSourceKind, QStringLiteral("database"));
    settings.setValue(kSource, location);
}

StudioSession::Source StudioSession::lastSource()
{
    QSettings settings;
    const QString kind = settings.value(kSourceKind).toString();
    Source source;
    source.location = settings.value(kSource).toString();
    if (source.location.isEmpty())
        return {};
    source.kind = kind == QLatin1String("file")       ? Source::Kind::File
                  : kind == QLatin1String("database") ? Source::Kind::Database
                                                      : Source::Kind::None;
    return source;
}

void StudioSession::rememberSearch(const Search &search)
{
    QStringList find;
    for (const std::string &id : search.query.find)
        find << QString::fromStdString(id);
    QSettings settings;
    settings.beginGroup(kSearch);
    settings.setValue(QStringLiteral("find"), find);
    settings.setValue(QStringLiteral("date"), QString::fromStdString(search.query.date.toString()));
    settings.setValue(QStringLiteral("start"), search.query.start);
    settings.setValue(QStringLiteral("deadline"), search.query.deadline);
    settings.setValue(QStringLiteral("from"), QString::fromStdString(search.query.from));
    settings.setValue(QStringLiteral("afterMinutes"), search.afterMinutes);
    settings.endGroup();
}

std::optional<StudioSession::Search> StudioSession::lastSearch()
{
    QSettings settings;
    settings.beginGroup(kSearch);
    const std::optional<Date> date = Date::parse(settings.value(QStringLiteral("date")).toString().toStdString());
    bool okStart = false, okDeadline = false;
    const double start = settings.value(QStringLiteral("start")).toDouble(&okStart);
    const double deadline = settings.value(QStringLiteral("deadline")).toDouble(&okDeadline);
    // Settings are input like any other: a hand-edited or foreign entry is ignored, not trusted.
    if (!date || !okStart || !okDeadline || !(start >= 0 && start < kDaySeconds) || !(deadline > 0 && deadline <= kDaySeconds))
        return std::nullopt;
    Search search;
    search.query.date = *date;
    search.query.start = start;
    search.query.deadline = deadline;
    search.query.from = settings.value(QStringLiteral("from")).toString().toStdString();
    for (const QString &id : settings.value(QStringLiteral("find")).toStringList())
        search.query.find.push_back(id.toStdString());
    search.afterMinutes = settings.value(QStringLiteral("afterMinutes"), true).toBool();
    return search;
}

} // namespace musb::ui
