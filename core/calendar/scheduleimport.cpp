#include "scheduleimport.h"

#include "csvschedule.h"
#include "document/cappedfile.h"
#include "document/qtstring.h"
#include "document/scheduleconflict.h"
#include "icalendarreader.h"
#include "itemsource.h"

#include <QFileInfo>
#include <QHash>
#include <QRegularExpression>
#include <QSet>

#include <algorithm>

namespace musb::calendar {

namespace {

constexpr qint64 kMaxImportBytes = 16 * 1024 * 1024;

QString clock(Seconds t)
{
    return qs(formatTimeOfDay(t)).left(5);
}

bool sameItem(const ScheduleItem &a, const ScheduleItem &b)
{
    return a.start == b.start && a.end == b.end && a.region == b.region && a.available == b.available
           && a.title == b.title && a.days == b.days && a.date == b.date;
}

bool sameAbsence(const Absence &a, const Absence &b)
{
    return a.from == b.from && a.to == b.to && a.reason == b.reason;
}

QString whenOf(const ScheduleItem &item)
{
    return doc::recurrenceText(item);
}

QString whenOf(const Absence &a)
{
    return a.from == a.to ? qs(a.from.toString()) : qs(a.from.toString() + "…" + a.to.toString());
}

/// A whole-word, case-insensitive pattern for key.
QRegularExpression wordPattern(const QString &key)
{
    return QRegularExpression(QStringLiteral("(?<![\\w])%1(?![\\w])").arg(QRegularExpression::escape(key)),
                              QRegularExpression::CaseInsensitiveOption | QRegularExpression::UseUnicodePropertiesOption);
}

/// Who, where and how available an entry is, by the mapping and the home's own ids and names.
class EntryMatcher
{
public:
    EntryMatcher(const Home &home, const CalendarMapping &mapping) : m_home(home), m_mapping(mapping)
    {
        for (auto it = mapping.residents.begin(); it != mapping.residents.end(); ++it)
            m_keys.push_back({it.key().toLower(), wordPattern(it.key()), it.value()});
        for (const Resident &p : home.residents)
            m_keys.push_back({qs(p.name).toLower(), wordPattern(qs(p.name)), {qs(p.id)}});
        for (const QString &word : mapping.everyone)
            m_everyone.push_back({word.toLower(), wordPattern(word), {}});
        for (auto it = mapping.regions.begin(); it != mapping.regions.end(); ++it)
            m_places.insert(it.key().toLower(), it.value());
    }

    /// Resident indices the entry is for; unmatched: the explicit names that match nobody.
    std::vector<int> residents(const CalendarEntry &entry, QStringList *unmatched, bool *everyone) const
    {
        std::vector<int> found;
        const auto add = [&](const QStringList &ids) {
            for (const QString &id : ids)
                if (const int i = m_home.residentIndex(id.toStdString());
                    i >= 0 && std::find(found.begin(), found.end(), i) == found.end())
                    found.push_back(i);
        };
        *everyone = false;
        if (!entry.residents.isEmpty()) {
            for (const QString &who : entry.residents) {
                const QStringList ids = idsNamed(who);
                if (ids.isEmpty())
                    *unmatched << who;
                add(ids);
            }
            return found;
        }
        for (const Key &k : m_everyone)
            if (matches(k, entry)) {
                *everyone = true;
                for (int i = 0; i < int(m_home.residents.size()); ++i)
                    found.push_back(i);
                return found;
            }
        for (const Key &k : m_keys)
            if (matches(k, entry))
                add(k.ids);
        std::sort(found.begin(), found.end());
        return found;
    }

    /// The region id of the entry for resident p, or nullopt.
    std::optional<std::string> region(const CalendarEntry &entry, const Resident &p) const
    {
        if (!entry.region.isEmpty())
            return m_home.findRegion(entry.region.toStdString()) ? std::optional(entry.region.toStdString())
                                                                 : std::nullopt;
        if (entry.location.isEmpty())
            return p.room;
        const QString where = entry.location.toLower();
        if (const auto it = m_places.constFind(where); it != m_places.constEnd())
            return m_home.findRegion(it->toStdString()) ? std::optional(it->toStdString()) : std::nullopt;
        for (const Region &r : m_home.regions)
            if (qs(r.id).toLower() == where || (!r.name.empty() && qs(r.name).toLower() == where))
                return r.id;
        const Region *inside = nullptr; // "Dining hall, ground floor": exactly one region named in it
        for (const Region &r : m_home.regions) {
            if (r.name.empty() || !wordPattern(qs(r.name)).match(entry.location).hasMatch())
                continue;
            if (inside)
                return std::nullopt;
            inside = &r;
        }
        return inside ? std::optional(inside->id) : std::nullopt;
    }

    bool available(const CalendarEntry &entry, bool group) const
    {
        if (entry.available)
            return *entry.available;
        for (const QString &c : entry.categories)
            for (auto it = m_mapping.available.begin(); it != m_mapping.available.end(); ++it)
                if (it.key().compare(c, Qt::CaseInsensitive) == 0)
                    return it.value();
        return group ? m_mapping.groupAvailable : m_mapping.individualAvailable;
    }

    /// What the user would map for an entry that matched nobody.
    static QString personKey(const CalendarEntry &entry)
    {
        if (!entry.residents.isEmpty())
            return entry.residents.first();
        if (!entry.emails.isEmpty())
            return entry.emails.first();
        if (!entry.categories.isEmpty())
            return entry.categories.first();
        return entry.summary;
    }

private:
    struct Key
    {
        QString lower;
        QRegularExpression word;
        QStringList ids;
    };

    QStringList idsNamed(const QString &who) const
    {
        if (m_home.findResident(who.toStdString()))
            return {who};
        for (const Resident &p : m_home.residents)
            if (qs(p.name).compare(who, Qt::CaseInsensitive) == 0)
                return {qs(p.id)};
        for (auto it = m_mapping.residents.begin(); it != m_mapping.residents.end(); ++it)
            if (it.key().compare(who, Qt::CaseInsensitive) == 0)
                return it.value();
        return {};
    }

    static bool matches(const Key &k, const CalendarEntry &entry)
    {
        const auto equal = [&](const QStringList &list) {
            return std::any_of(list.begin(), list.end(), [&](const QString &s) { return s.toLower() == k.lower; });
        };
        return equal(entry.emails) || equal(entry.names) || equal(entry.categories)
               || (!k.lower.isEmpty() && k.word.match(entry.summary).hasMatch());
    }

    const Home &m_home;
    const CalendarMapping &m_mapping;
    std::vector<Key> m_keys;
    std::vector<Key> m_everyone;
    QHash<QString, QString> m_places;
};

/// An item the files give a resident, with where it came from.
struct NewItem
{
    ScheduleItem item;
    ItemSource source;
    QString summary;
};

struct NewAbsence
{
    Absence absence;
    ItemSource source;
};

QString itemKey(const ItemSource &source, const ScheduleItem &item)
{
    return source.uid + u'|' + whenOf(item);
}

QString absenceKey(const ItemSource &source, const Absence &a)
{
    return source.uid + u'|' + qs(a.from.toString());
}

QString detailOf(const Home &home, const ScheduleItem &item)
{
    const Region *r = home.findRegion(item.region);
    return QStringLiteral("%1–%2 in %3, %4")
        .arg(clock(item.start), clock(item.end), r && !r->name.empty() ? qs(r->name) : qs(item.region),
             item.available ? QStringLiteral("may be disturbed") : QStringLiteral("not to be disturbed"));
}

void addUnmatched(std::vector<Unmatched> &list, const QString &key, const CalendarEntry &entry)
{
    for (Unmatched &u : list)
        if (u.key.compare(key, Qt::CaseInsensitive) == 0) {
            ++u.events;
            return;
        }
    list.push_back({key, entry.summary, entry.uid, entry.when(), 1});
}

/// A resident's list (schedule items or absences), each with its unknown members, which leave
/// extras (keyed "resident-id#index").
template <class T>
std::vector<std::pair<T, QJsonObject>> takeWithMembers(const std::string &residentId, const std::vector<T> &items,
                                                       QHash<QString, QJsonObject> &extras)
{
    std::vector<std::pair<T, QJsonObject>> out;
    for (size_t i = 0; i < items.size(); ++i)
        out.emplace_back(items[i], extras.take(doc::HomeDocument::itemKey(residentId, qsizetype(i))));
    return out;
}

/// The list again, in kept's order, the members kept under the items' new indices.
template <class T>
void putWithMembers(const std::string &residentId, const std::vector<std::pair<T, QJsonObject>> &kept,
                    std::vector<T> &items, QHash<QString, QJsonObject> &extras)
{
    items.clear();
    for (size_t k = 0; k < kept.size(); ++k) {
        items.push_back(kept[k].first);
        if (!kept[k].second.isEmpty())
            extras.insert(doc::HomeDocument::itemKey(residentId, qsizetype(k)), kept[k].second);
    }
}

/// Merges the new items of one resident into the schedule (see previewImport).
class ResidentMerge
{
public:
    ResidentMerge(ImportPreview &preview, int resident, const QSet<QString> &files, const QSet<QString> &uids,
                  const ImportWindow &window)
        : m_preview(preview), m_index(resident), m_files(files), m_uids(uids), m_window(window)
    {
    }

    void items(const std::vector<NewItem> &incoming);
    void absences(const std::vector<NewAbsence> &incoming);

private:
    bool isPrevious(const ItemSource &source) const
    {
        return !source.isEmpty() && (m_files.contains(source.file) || m_uids.contains(source.uid));
    }
    Resident &resident() { return m_preview.result.home.residents[size_t(m_index)]; }
    void change(ItemChange::Kind kind, const QString &title, const QString &when, const QString &detail,
                const ItemSource &source)
    {
        const Resident &p = resident();
        m_preview.changes.push_back({kind, qs(p.id), qs(p.name), title, when, detail, source.uid, source.file});
    }

    ImportPreview &m_preview;
    int m_index;
    const QSet<QString> &m_files;
    const QSet<QString> &m_uids;
    ImportWindow m_window;
};

void ResidentMerge::items(const std::vector<NewItem> &incoming)
{
    doc::HomeDocument &d = m_preview.result;
    Resident &p = resident();
    const Home &home = d.home;
    std::vector<std::pair<ScheduleItem, QJsonObject>> kept;
    std::vector<bool> used(incoming.size(), false);
    std::vector<size_t> fresh; // indices into kept of items added or changed (for conflicts)
    for (const auto &[old, extra] : takeWithMembers(p.id, p.schedule, d.extraScheduleItem)) {
        const ItemSource source = sourceOf(extra);
        if (!isPrevious(source) || (old.date && *old.date < m_window.from)) {
            kept.emplace_back(old, extra);
            continue;
        }
        const QString oldKey = itemKey(source, old);
        size_t match = incoming.size();
        for (size_t n = 0; n < incoming.size() && match == incoming.size(); ++n)
            if (!used[n] && itemKey(incoming[n].source, incoming[n].item) == oldKey)
                match = n;
        if (match == incoming.size()) {
            change(ItemChange::Kind::Removed, qs(old.title), whenOf(old), detailOf(home, old), source);
            continue;
        }
        used[match] = true;
        const NewItem &now = incoming[match];
        // The same item from another file (an export read back): the schedule did not change,
        // only where the item now comes from, which is kept for the next import.
        if (sameItem(now.item, old)) {
            ++m_preview.unchanged;
        } else {
            change(ItemChange::Kind::Changed, qs(now.item.title), whenOf(now.item), detailOf(home, now.item), now.source);
            fresh.push_back(kept.size());
        }
        kept.emplace_back(now.item, withSource(extra, now.source));
    }
    for (size_t n = 0; n < incoming.size(); ++n) {
        if (used[n])
            continue;
        const NewItem &now = incoming[n];
        const bool already = std::any_of(kept.begin(), kept.end(),
                                         [&](const auto &k) { return sameItem(k.first, now.item); });
        if (already) {
            ++m_preview.unchanged;
            continue;
        }
        change(ItemChange::Kind::Added, qs(now.item.title), whenOf(now.item), detailOf(home, now.item), now.source);
        fresh.push_back(kept.size());
        kept.emplace_back(now.item, withSource({}, now.source));
    }
    // Conflicts: each new or changed item against the items kept and the new ones before it.
    Resident check = p;
    check.schedule.clear();
    std::vector<bool> isFresh(kept.size(), false);
    for (const size_t f : fresh)
        isFresh[f] = true;
    for (size_t k = 0; k < kept.size(); ++k)
        if (!isFresh[k])
            check.schedule.push_back(kept[k].first);
    // A few overlaps are listed one by one; many (a calendar read in the wrong zone shifts every
    // item onto its neighbour) are the first few and one line for the rest of this resident's.
    constexpr size_t kListed = 3;
    size_t overlaps = 0;
    QString lastFile;
    for (const size_t f : fresh) {
        const ScheduleItem &item = kept[f].first;
        if (const auto why = doc::scheduleConflict(check, item)) {
            const ItemSource source = sourceOf(kept[f].second);
            if (++overlaps <= kListed)
                m_preview.problems.push_back({Problem::Severity::Error, source.file, source.uid, qs(item.title),
                                              whenOf(item), *why});
            lastFile = source.file;
        }
        check.schedule.push_back(item);
    }
    if (overlaps > kListed)
        m_preview.problems.push_back(
            {Problem::Severity::Error, lastFile, {}, {}, {},
             QStringLiteral("%1 more items of %2 overlap others; if their times look shifted by whole hours, the "
                            "calendar and the home are in different time zones (set the home's: --time-zone)")
                 .arg(overlaps - kListed)
                 .arg(qs(p.id))});
    putWithMembers(p.id, kept, p.schedule, d.extraScheduleItem);
}

void ResidentMerge::absences(const std::vector<NewAbsence> &incoming)
{
    doc::HomeDocument &d = m_preview.result;
    Resident &p = resident();
    std::vector<std::pair<Absence, QJsonObject>> kept;
    std::vector<bool> used(incoming.size(), false);
    for (const auto &[old, extra] : takeWithMembers(p.id, p.absent, d.extraAbsence)) {
        const ItemSource source = sourceOf(extra);
        if (!isPrevious(source) || old.to < m_window.from) {
            kept.emplace_back(old, extra);
            continue;
        }
        size_t match = incoming.size();
        for (size_t n = 0; n < incoming.size() && match == incoming.size(); ++n)
            if (!used[n] && absenceKey(incoming[n].source, incoming[n].absence) == absenceKey(source, old))
                match = n;
        if (match == incoming.size()) {
            change(ItemChange::Kind::Removed, qs(old.reason), whenOf(old), QStringLiteral("absent"), source);
            continue;
        }
        used[match] = true;
        const NewAbsence &now = incoming[match];
        if (sameAbsence(now.absence, old)) // from another file or not: unchanged
            ++m_preview.unchanged;
        else
            change(ItemChange::Kind::Changed, qs(now.absence.reason), whenOf(now.absence), QStringLiteral("absent"),
                   now.source);
        kept.emplace_back(now.absence, withSource(extra, now.source));
    }
    for (size_t n = 0; n < incoming.size(); ++n) {
        if (used[n])
            continue;
        const NewAbsence &now = incoming[n];
        if (std::any_of(kept.begin(), kept.end(), [&](const auto &k) { return sameAbsence(k.first, now.absence); })) {
            ++m_preview.unchanged;
            continue;
        }
        change(ItemChange::Kind::Added, qs(now.absence.reason), whenOf(now.absence), QStringLiteral("absent"), now.source);
        kept.emplace_back(now.absence, withSource({}, now.source));
    }
    putWithMembers(p.id, kept, p.absent, d.extraAbsence);
}

} // namespace

std::optional<ImportSource> readImportSource(const QString &path, QString *error)
{
    doc::ReadFailure failure;
    std::optional<QByteArray> bytes = doc::readCapped(path, kMaxImportBytes, &failure);
    if (!bytes) {
        *error = failure.tooLarge ? QStringLiteral("%1: the file is larger than 16 MiB").arg(path)
                                  : QStringLiteral("%1: cannot read it: %2").arg(path, failure.reason);
        return std::nullopt;
    }
    return ImportSource{path, std::move(*bytes)};
}

bool ImportPreview::ok() const
{
    return std::none_of(problems.begin(), problems.end(), [](const Problem &p) { return p.isError(); });
}

int ImportPreview::count(ItemChange::Kind kind) const
{
    return int(std::count_if(changes.begin(), changes.end(), [&](const ItemChange &c) { return c.kind == kind; }));
}

ImportPreview previewImport(const doc::HomeDocument &home, const std::vector<ImportSource> &sources,
                            const ImportOptions &options)
{
    ImportPreview preview;
    preview.result = home;
    QStringList mappingErrors;
    const CalendarMapping mapping = options.mapping ? *options.mapping : mappingOf(home, &mappingErrors);
    for (const QString &e : mappingErrors)
        preview.problems.push_back({Problem::Severity::Error, {}, {}, {}, {}, e});
    if (options.mapping)
        setMapping(preview.result, mapping);
    for (auto it = mapping.regions.begin(); it != mapping.regions.end(); ++it)
        if (!home.home.findRegion(it.value().toStdString()))
            preview.problems.push_back({Problem::Severity::Error, {}, {}, {}, {},
                                        QStringLiteral("the mapping sends “%1” to the unknown region %2").arg(it.key(), it.value())});
    for (auto it = mapping.residents.begin(); it != mapping.residents.end(); ++it)
        for (const QString &id : it.value())
            if (!home.home.findResident(id.toStdString()))
                preview.problems.push_back({Problem::Severity::Error, {}, {}, {}, {},
                                            QStringLiteral("the mapping sends “%1” to the unknown resident %2").arg(it.key(), id)});

    const QString zone = timeZoneOf(home);
    QSet<QString> files;
    QSet<QString> uids;
    std::vector<std::vector<NewItem>> items(home.home.residents.size());
    std::vector<std::vector<NewAbsence>> absences(home.home.residents.size());
    const EntryMatcher matcher(home.home, mapping);
    for (const ImportSource &source : sources) {
        const QString file = QFileInfo(source.name).fileName();
        files.insert(file);
        ReadResult read = (isCsvFileName(source.name) && !looksLikeICalendar(source.bytes))
                              ? readCsv(source.bytes, file, options.window)
                              : readICalendar(source.bytes, file, zone, options.window);
        preview.outsideWindow += read.outsideWindow;
        // Times in a zone, into a home that names none: this machine's zone would be taken for
        // the home's, silently (a Berlin 23:30 became 22:30 on a UTC machine). Refuse, naming them.
        QStringList foreign;
        for (const QString &z : read.zones)
            if (z != zone)
                foreign << z;
        if (!hasTimeZone(home) && !foreign.isEmpty())
            preview.problems.push_back(
                {Problem::Severity::Error, file, {}, {}, {},
                 QStringLiteral("its times are in %1, and the home names no time zone (this machine's is %2): set the "
                                "home's time zone first (musb schedule import --time-zone %3)")
                     .arg(foreign.join(QStringLiteral(", ")), zone, foreign.first())});
        for (Problem &p : read.problems)
            preview.problems.push_back(std::move(p));
        for (const QString &uid : read.cancelled)
            uids.insert(uid);
        for (const CalendarEntry &entry : read.entries) {
            uids.insert(entry.uid);
            QStringList unknown;
            bool everyone = false;
            const std::vector<int> who = matcher.residents(entry, &unknown, &everyone);
            for (const QString &name : unknown) {
                addUnmatched(preview.unmatchedPeople, name, entry);
                preview.problems.push_back({Problem::Severity::Error, file, entry.uid, entry.summary, entry.when(),
                                            QStringLiteral("names “%1”, who is no resident of the home").arg(name)});
            }
            if (who.empty()) {
                if (unknown.isEmpty()) {
                    addUnmatched(preview.unmatchedPeople, EntryMatcher::personKey(entry), entry);
                    preview.problems.push_back({Problem::Severity::Warning, file, entry.uid, entry.summary, entry.when(),
                                                QStringLiteral("is for nobody of the home (left out; map an attendee, "
                                                               "a category or a name to a resident)")});
                }
                continue;
            }
            const bool group = everyone || who.size() > 1;
            const ItemSource itemSource{file, entry.uid};
            for (const int r : who) {
                const Resident &p = home.home.residents[size_t(r)];
                if (entry.kind == CalendarEntry::Kind::Absence) {
                    absences[size_t(r)].push_back({{entry.from, entry.to, entry.summary.toStdString()}, itemSource});
                    continue;
                }
                const auto region = matcher.region(entry, p);
                if (!region) {
                    const QString where = entry.region.isEmpty() ? entry.location : entry.region;
                    addUnmatched(preview.unmatchedPlaces, where, entry);
                    preview.problems.push_back({Problem::Severity::Error, file, entry.uid, entry.summary, entry.when(),
                                                QStringLiteral("takes place in “%1”, which matches no region").arg(where)});
                    break;
                }
                ScheduleItem item;
                item.start = entry.start;
                item.end = entry.end;
                item.region = *region;
                item.available = matcher.available(entry, group);
                item.title = entry.summary.toStdString();
                item.days = entry.days;
                item.date = entry.date;
                auto &list = items[size_t(r)];
                if (std::none_of(list.begin(), list.end(), [&](const NewItem &n) { return sameItem(n.item, item); }))
                    list.push_back({std::move(item), itemSource, entry.summary});
            }
        }
    }
    for (size_t r = 0; r < home.home.residents.size(); ++r) {
        ResidentMerge merge(preview, int(r), files, uids, options.window);
        merge.items(items[r]);
        merge.absences(absences[r]);
    }
    return preview;
}

} // namespace musb::calendar
