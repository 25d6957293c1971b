#include "store.h"

#include "connection.h"
#include "hometables.h"
#include "learnedtable.h"
#include "schema.h"
#include "storeerror.h"
#include "transaction.h"

#include "document/homefile.h"
#include "document/qtstring.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QSqlError>
#include <QSqlQuery>
#include <QSysInfo>

#include <cmath>
#include <map>

namespace musb::store {

namespace {

/// The levels' map copies an import stores: for each level that names a map, the copy the
/// document carries (saveHome keeps a stored copy where the document carries none).
QHash<QString, MapUnderlay> levelMapsOf(const doc::HomeDocument &document)
{
    QHash<QString, MapUnderlay> maps;
    for (const musb::Level &level : document.home.levels)
        if (const auto carried = document.levelMaps.constFind(qs(level.id));
            !level.map.empty() && carried != document.levelMaps.cend())
            maps.insert(qs(level.id), *carried);
    return maps;
}

constexpr int kDefaultRetentionDays = 30;
constexpr int kMaxRetentionDays = 36500;
constexpr qint64 kDayMs = 24LL * 3600 * 1000;

QString dayText(const Date &date)
{
    return qs(date.toString());
}

Date dateOf(const QDate &date)
{
    return Date{date.year(), date.month(), date.day()};
}

QDateTime instant(const QVariant &ms)
{
    return QDateTime::fromMSecsSinceEpoch(ms.toLongLong());
}

QString when(const QDateTime &time)
{
    return time.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

/// The oldest day whose detections are kept when today is today.
Date firstKeptDay(const QDate &today, int retentionDays)
{
    return Date::fromDaysSinceEpoch(dateOf(today).daysSinceEpoch() - retentionDays);
}

} // namespace

QString defaultIdentity()
{
    QString user;
    for (const char *name : {"USER", "LOGNAME", "USERNAME"})
        if (user.isEmpty())
            user = qEnvironmentVariable(name);
    if (user.isEmpty())
        user = QDir::home().dirName(); // e.g. a service without a login environment
    return user + u'@' + QSysInfo::machineHostName();
}

Store::Store(const QString &db, const OpenOptions &options)
    : Store(Location::parse(db), options)
{}

Store::Store(const Location &location, const OpenOptions &options)
    : m_connection(std::make_unique<Connection>(location, options.create))
    , m_identity(options.identity.isEmpty() ? defaultIdentity() : options.identity)
{
    open(options);
}

Store::~Store() = default;

void Store::open(const OpenOptions &options)
{
    // Whatever will write must first know the whole file sound: never write into damage.
    if (!options.readOnly || Schema::version(*m_connection) != Schema::latest())
        m_connection->verify();
    m_openedVersion = Schema::migrate(*m_connection, options.create);
    if (options.readOnly)
        return;
    m_connection->enableWal(); // only now: the file is known to be ours and current
    if (options.purge)
        purge();
}

std::unique_ptr<Store> Store::openDefault(const QString &seedHomeFile, OpenOptions options)
{
    const Location location = Location::defaultSqlite();
    const bool firstUse = !QFileInfo::exists(location.path);
    options.create = true;
    options.readOnly = options.readOnly && !firstUse; // seeding writes
    auto store = std::make_unique<Store>(location, options);
    if (!firstUse || !store->homes().empty())
        return store;
    doc::LoadResult seed = doc::loadHomeFile(seedHomeFile);
    if (seed.ok()) {
        ImportOptions import;
        QString why; // a seed without its map is still a seed
        if (!seed.document->mapPath.isEmpty())
            import.map = readMapUnderlay(seedHomeFile, seed.document->mapPath, &why);
        doc::readLevelMaps(*seed.document, seedHomeFile);
        store->importHome(*seed.document, import);
    }
    return store;
}

const Location &Store::location() const
{
    return m_connection->location();
}

QString Store::display() const
{
    return location().display();
}

int Store::schemaVersion() const
{
    return Schema::version(*m_connection);
}

qint64 Store::homeId(const QString &name) const
{
    const QVariant id = m_connection->scalar(QStringLiteral("SELECT id FROM homes WHERE name = ?"), {name});
    if (!id.isNull())
        return id.toLongLong();
    QStringList names;
    QSqlQuery q = m_connection->exec(QStringLiteral("SELECT name FROM homes ORDER BY name"));
    while (q.next())
        names << u'"' + q.value(0).toString() + u'"';
    throw StoreError(StoreError::Kind::NotFound,
                     QStringLiteral("there is no home \"%1\" in %2 (%3)")
                         .arg(name, display(),
                              names.isEmpty() ? QStringLiteral("it holds no home")
                                              : QStringLiteral("homes: ") + names.join(u", ")));
}

// ---- homes -----------------------------------------------------------------------------------

std::vector<HomeSummary> Store::homes() const
{
    QSqlQuery q = m_connection->exec(QStringLiteral(
        "SELECT name, row_version, updated_by, updated_at, "
        "(SELECT count(*) FROM regions r WHERE r.home_id = h.id), "
        "(SELECT count(*) FROM residents p WHERE p.home_id = h.id) FROM homes h ORDER BY name"));
    std::vector<HomeSummary> homes;
    while (q.next())
        homes.push_back({q.value(0).toString(), q.value(1).toLongLong(), q.value(4).toInt(), q.value(5).toInt(),
                         q.value(2).toString(), instant(q.value(3))});
    return homes;
}

bool Store::hasHome(const QString &name) const
{
    return !m_connection->scalar(QStringLiteral("SELECT id FROM homes WHERE name = ?"), {name}).isNull();
}

qint64 Store::importHome(const doc::HomeDocument &document, const ImportOptions &options)
{
    const QString name = qs(document.home.name);
    if (name.isEmpty())
        throw StoreError(StoreError::Kind::Invalid, QStringLiteral("the home has no name (musb.name)"));
    const HomeTables tables(*m_connection);
    Transaction transaction(*m_connection);
    const QVariant existing = m_connection->scalar(QStringLiteral("SELECT id FROM homes WHERE name = ?"), {name});
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    qint64 id = 0;
    if (existing.isNull()) {
        id = tables.insertHome(document, m_identity, now);
    } else {
        if (!options.replace)
            throw StoreError(StoreError::Kind::Exists,
                             QStringLiteral("%1 already holds a home named \"%2\": replace it to overwrite it")
                                 .arg(display(), name));
        id = existing.toLongLong();
        tables.updateHome(id, document, m_identity, now, std::nullopt);
    }
    tables.writeContents(id, document, options.progress);
    tables.writeMap(id, options.map ? options.map : document.map);
    tables.writeLevelMaps(id, levelMapsOf(document));
    const qint64 version = m_connection->scalar(QStringLiteral("SELECT row_version FROM homes WHERE id = ?"), {id}).toLongLong();
    transaction.commit();
    return version;
}

StoredHome Store::loadHome(const QString &name) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    const qint64 id = homeId(name);
    StoredHome stored;
    stored.document = HomeTables(*m_connection).read(id);
    stored.document.map = HomeTables(*m_connection).readMap(id); // the map lives with the home
    stored.document.levelMaps = HomeTables(*m_connection).readLevelMaps(id); // and each level's
    QSqlQuery q = m_connection->exec(QStringLiteral("SELECT row_version, updated_by, updated_at FROM homes WHERE id = ?"), {id});
    if (q.next()) {
        stored.version = q.value(0).toLongLong();
        stored.updatedBy = q.value(1).toString();
        stored.updatedAt = instant(q.value(2));
    }
    q.finish();
    snapshot.commit();
    return stored;
}

std::optional<MapUnderlay> Store::mapUnderlay(const QString &name) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    std::optional<MapUnderlay> map = HomeTables(*m_connection).readMap(homeId(name));
    snapshot.commit();
    return map;
}

qint64 Store::saveHome(const QString &storedName, const doc::HomeDocument &document, qint64 baseVersion)
{
    const QString name = qs(document.home.name);
    if (name.isEmpty())
        throw StoreError(StoreError::Kind::Invalid, QStringLiteral("the home has no name (musb.name)"));
    const HomeTables tables(*m_connection);
    Transaction transaction(*m_connection);
    const qint64 id = homeId(storedName);
    if (name != storedName && hasHome(name))
        throw StoreError(StoreError::Kind::Exists,
                         QStringLiteral("%1 already holds a home named \"%2\"").arg(display(), name));
    // Compare-and-set on the row version: of two workstations saving the same version, one wins.
    if (!tables.updateHome(id, document, m_identity, QDateTime::currentMSecsSinceEpoch(), baseVersion)) {
        QSqlQuery q = m_connection->exec(QStringLiteral("SELECT row_version, updated_by, updated_at FROM homes WHERE id = ?"), {id});
        q.next();
        const qint64 stored = q.value(0).toLongLong();
        const QString by = q.value(1).toString();
        const QDateTime at = instant(q.value(2));
        throw ConflictError(QStringLiteral("home \"%1\" was changed by %2 at %3 (it is now version %4, your copy is "
                                           "version %5): not saved; reload it and make your change again")
                                .arg(storedName, by.isEmpty() ? QStringLiteral("someone") : by, when(at))
                                .arg(stored)
                                .arg(baseVersion),
                            stored, by, at);
    }
    tables.writeContents(id, document);
    // A new underlay replaces the stored one in the same transaction; a document that carries
    // no copy (loaded before it was stored) keeps the stored one while it names a map at all.
    // Compared by digest: a save that changed no map reads no image.
    if (document.map || document.mapPath.isEmpty()) {
        const std::optional<HomeTables::MapDigest> stored = tables.mapDigest(id);
        if (document.map ? !(stored && stored->isOf(*document.map)) : stored.has_value())
            tables.writeMap(id, document.map);
    }
    // Each level's the same way: the document's copy, else the stored one while the level names a map.
    const QHash<QString, HomeTables::MapDigest> storedLevelMaps = tables.levelMapDigests(id);
    QSet<QString> kept;
    for (const musb::Level &level : document.home.levels) {
        if (level.map.empty())
            continue;
        const QString key = qs(level.id);
        if (const auto carried = document.levelMaps.constFind(key); carried != document.levelMaps.cend()) {
            if (const auto stored = storedLevelMaps.constFind(key); stored == storedLevelMaps.cend() || !stored->isOf(*carried))
                tables.writeLevelMap(id, key, *carried);
            kept << key;
        } else if (storedLevelMaps.contains(key)) {
            kept << key;
        }
    }
    QStringList gone;
    for (auto stored = storedLevelMaps.cbegin(); stored != storedLevelMaps.cend(); ++stored)
        if (!kept.contains(stored.key()))
            gone << stored.key();
    tables.removeLevelMaps(id, gone);
    transaction.commit();
    return baseVersion + 1;
}

void Store::removeHome(const QString &name)
{
    Transaction transaction(*m_connection);
    m_connection->exec(QStringLiteral("DELETE FROM homes WHERE id = ?"), {homeId(name)});
    transaction.commit();
}

// ---- detections and L_l ----------------------------------------------------------------------

namespace {

QSet<QString> keys(const Connection &c, const QString &sql, qint64 id)
{
    QSet<QString> result;
    QSqlQuery q = c.exec(sql, {id});
    while (q.next())
        result << q.value(0).toString();
    return result;
}

std::vector<Detection> readDetections(const Connection &c, qint64 id, const Date &date)
{
    QSqlQuery q = c.exec(QStringLiteral("SELECT resident, region, time_of_day, source, id FROM detections "
                                        "WHERE home_id = ? AND day = ? ORDER BY time_of_day, id"),
                         {id, dayText(date)});
    std::vector<Detection> detections;
    while (q.next()) {
        const QString name = q.value(3).toString();
        const std::optional<DetectionSource> source = parseDetectionSource(name.toStdString());
        if (!source)
            throw StoreError(StoreError::Kind::Damaged,
                             QStringLiteral("%1: detection %2 of %3 has the source \"%4\": neither \"robot\" nor \"staff\"")
                                 .arg(c.location().display(), q.value(4).toString(), dayText(date), name));
        detections.push_back({q.value(0).toString().toStdString(), q.value(1).toString().toStdString(),
                              q.value(2).toDouble(), *source});
    }
    return detections;
}

std::vector<RegionSearch> readSearches(const Connection &c, qint64 id, const Date &date)
{
    QSqlQuery q = c.exec(QStringLiteral("SELECT region, start_time, end_time FROM searches "
                                        "WHERE home_id = ? AND day = ? ORDER BY start_time, id"),
                         {id, dayText(date)});
    std::vector<RegionSearch> searches;
    while (q.next())
        searches.push_back({q.value(0).toString().toStdString(), q.value(1).toDouble(), q.value(2).toDouble()});
    return searches;
}

bool insideTheDay(Seconds t) { return std::isfinite(t) && t >= 0 && t <= kDaySeconds; }

} // namespace

void Store::requireKept(const Date &date, const char *what) const
{
    const int days = retentionDays();
    if (date < firstKeptDay(QDate::currentDate(), days))
        throw StoreError(StoreError::Kind::Invalid, QStringLiteral("%1 of %2 are older than the %3 days %4 keeps them: not recorded")
                                                        .arg(QLatin1String(what), dayText(date)).arg(days).arg(display()));
}

void Store::addDetections(const QString &home, const Date &date, const std::vector<Detection> &detections)
{
    requireKept(date, "detections");
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    const QSet<QString> residents = keys(*m_connection, QStringLiteral("SELECT resident_key FROM residents WHERE home_id = ?"), id);
    const QSet<QString> regions = keys(*m_connection, QStringLiteral("SELECT region_key FROM regions WHERE home_id = ?"), id);
    QSqlQuery insert = m_connection->prepare(QStringLiteral(
        "INSERT INTO detections (home_id, resident, region, day, time_of_day, recorded_at, source) "
        "VALUES (?, ?, ?, ?, ?, ?, ?)"));
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    for (const Detection &d : detections) {
        if (!residents.contains(qs(d.resident)))
            throw StoreError(StoreError::Kind::Invalid, QStringLiteral("home \"%1\" has no resident \"%2\"").arg(home, qs(d.resident)));
        if (!regions.contains(qs(d.region)))
            throw StoreError(StoreError::Kind::Invalid, QStringLiteral("home \"%1\" has no region \"%2\"").arg(home, qs(d.region)));
        if (!insideTheDay(d.time))
            throw StoreError(StoreError::Kind::Invalid, QStringLiteral("a detection of %1 at %2 s is not inside the day")
                                                            .arg(qs(d.resident)).arg(d.time));
        for (const QVariant &value : QVariantList{id, qs(d.resident), qs(d.region), dayText(date), d.time, now,
                                                  QLatin1String(detectionSourceName(d.source))})
            insert.addBindValue(value);
        m_connection->exec(insert);
    }
    transaction.commit();
}

void Store::addSearches(const QString &home, const Date &date, const std::vector<RegionSearch> &searches)
{
    requireKept(date, "searches");
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    const QSet<QString> regions = keys(*m_connection, QStringLiteral("SELECT region_key FROM regions WHERE home_id = ?"), id);
    QSqlQuery insert = m_connection->prepare(QStringLiteral(
        "INSERT INTO searches (home_id, region, day, start_time, end_time, recorded_at) VALUES (?, ?, ?, ?, ?, ?)"));
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    for (const RegionSearch &search : searches) {
        if (!regions.contains(qs(search.region)))
            throw StoreError(StoreError::Kind::Invalid, QStringLiteral("home \"%1\" has no region \"%2\"").arg(home, qs(search.region)));
        if (!insideTheDay(search.start) || !insideTheDay(search.end) || search.end < search.start)
            throw StoreError(StoreError::Kind::Invalid, QStringLiteral("a search of %1 from %2 s to %3 s is not a span inside the day")
                                                            .arg(qs(search.region)).arg(search.start).arg(search.end));
        for (const QVariant &value : QVariantList{id, qs(search.region), dayText(date), search.start, search.end, now})
            insert.addBindValue(value);
        m_connection->exec(insert);
    }
    transaction.commit();
}

std::vector<RegionSearch> Store::searches(const QString &home, const Date &date) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    std::vector<RegionSearch> result = readSearches(*m_connection, homeId(home), date);
    snapshot.commit();
    return result;
}

std::vector<Detection> Store::detections(const QString &home, const Date &date) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    std::vector<Detection> result = readDetections(*m_connection, homeId(home), date);
    snapshot.commit();
    return result;
}

bool Store::removeDetection(const QString &home, const Date &date, const Detection &detection)
{
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    // Equal rows are interchangeable: remove the newest of them, so an undone add leaves the rest.
    const QVariant row = m_connection->scalar(
        QStringLiteral("SELECT MAX(id) FROM detections WHERE home_id = ? AND day = ? AND resident = ? AND region = ? "
                       "AND time_of_day = ? AND source = ?"),
        {id, dayText(date), qs(detection.resident), qs(detection.region), detection.time,
         QLatin1String(detectionSourceName(detection.source))});
    if (row.isNull())
        return false;
    m_connection->exec(QStringLiteral("DELETE FROM detections WHERE id = ?"), {row});
    transaction.commit();
    return true;
}

LearnedBehaviour Store::learnedBehaviour(const QString &name, const Home &home) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    LearnedState state = LearnedTable(*m_connection).read(homeId(name), home);
    snapshot.commit();
    return std::move(state.behaviour);
}

LearnOutcome Store::learn(const QString &home, const Date &date)
{
    const Date today = dateOf(QDate::currentDate());
    if (today < date)
        throw StoreError(StoreError::Kind::Invalid,
                         QStringLiteral("%1 has not ended yet: it cannot be learned").arg(dayText(date)));
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    // Claim the day first: a second learner of the same day waits here, then finds it taken.
    QSqlQuery claim = m_connection->exec(QStringLiteral("INSERT INTO learned_days (home_id, day, learned_at, detections) "
                                                        "VALUES (?, ?, ?, 0) ON CONFLICT (home_id, day) DO NOTHING"),
                                         {id, dayText(date), now});
    if (claim.numRowsAffected() == 0) {
        const QVariant at = m_connection->scalar(
            QStringLiteral("SELECT learned_at FROM learned_days WHERE home_id = ? AND day = ?"), {id, dayText(date)});
        const int minDays = m_connection->scalar(QStringLiteral("SELECT learned_min_days FROM homes WHERE id = ?"), {id}).toInt();
        return LearnOutcome{false, 0, 0, 0, 0, instant(at), LearnedTable(*m_connection).daysSeen(id), minDays}; // the guard rolls back
    }
    const doc::HomeDocument stored = HomeTables(*m_connection).read(id);
    const Home &h = stored.home;
    const LearnedTable table(*m_connection);
    LearnedState state = table.read(id, h);

    // Her sightings and the robot's searches, by region index.
    std::map<std::string, std::vector<LearnedBehaviour::Observation>> seen;
    int counted = 0;
    for (const Detection &d : readDetections(*m_connection, id, date)) {
        const int region = h.regionIndex(d.region);
        if (region < 0 || !h.findResident(d.resident))
            continue; // a room or resident removed since: nothing to learn about them
        seen[d.resident].push_back({d.time, region});
        ++counted;
    }
    std::vector<LearnedBehaviour::Look> looks;
    for (const RegionSearch &search : readSearches(*m_connection, id, date))
        if (const int region = h.regionIndex(search.region); region >= 0 && search.end > search.start)
            looks.push_back({search.start, search.end, region});
    const Weekday weekday = date.weekday();
    int residents = 0, missedLooks = 0;
    for (const Resident &resident : h.residents) {
        const std::vector<LearnedBehaviour::Observation> &observations = seen[resident.id];
        std::vector<LearnedBehaviour::Look> spans; // a sighting is an instant
        for (const LearnedBehaviour::Observation &o : observations)
            spans.push_back({o.time, o.time, o.region});
        const std::vector<LearnedBehaviour::Look> missed = LearnedBehaviour::missedBy(looks, spans);
        // Eq. 5–6 and the searches that missed her, into the all-days table and the weekday's (SPEC §15).
        const std::vector<int> taught = state.behaviour.learnDay(resident.id, weekday, observations, missed, h.params.alpha);
        if (taught.empty())
            continue;
        for (LearnedState::Slots *slotsOf : {&state.learnedSlots, &state.weekdaySlots[size_t(weekday)]}) {
            std::vector<bool> &learned = (*slotsOf)[resident.id];
            learned.resize(size_t(state.behaviour.slotCount()), false);
            for (const int k : taught)
                learned[size_t(k)] = true;
        }
        table.write(id, h, state, resident.id);
        ++residents;
        missedLooks += int(missed.size());
    }
    m_connection->exec(QStringLiteral("UPDATE learned_days SET detections = ?, searches = ?, weekday_learned = 1 "
                                      "WHERE home_id = ? AND day = ?"),
                       {counted, int(looks.size()), id, dayText(date)});
    const std::array<int, 7> days = table.daysSeen(id);
    transaction.commit();
    return LearnOutcome{true, counted, int(looks.size()), missedLooks, residents, instant(now), days, h.params.learnedMinDays};
}

// ---- plans -----------------------------------------------------------------------------------

qint64 Store::recordPlan(const QString &home, const Date &date, const std::vector<std::string> &residents,
                         const QByteArray &planJson, const QString &robot)
{
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    QSqlQuery insert = m_connection->exec(
        QStringLiteral("INSERT INTO plan_history (home_id, day, sent_at, sent_by, robot, plan) VALUES (?, ?, ?, ?, ?, ?) "
                       "RETURNING id"),
        {id, dayText(date), QDateTime::currentMSecsSinceEpoch(), m_identity, robot.isNull() ? QStringLiteral("") : robot,
         QString::fromUtf8(planJson)});
    if (!insert.next())
        m_connection->fail(insert.lastError(), QStringLiteral("INSERT INTO plan_history"));
    const qint64 plan = insert.value(0).toLongLong();
    insert.finish();
    QSet<QString> seen;
    for (const std::string &resident : residents)
        if (!seen.contains(qs(resident))) {
            seen << qs(resident);
            m_connection->exec(QStringLiteral("INSERT INTO plan_residents (plan_id, resident) VALUES (?, ?)"),
                               {plan, qs(resident)});
        }
    transaction.commit();
    return plan;
}

std::vector<PlanRecord> Store::plans(const QString &home) const
{
    Transaction snapshot(*m_connection, Transaction::Mode::Read);
    const qint64 id = homeId(home);
    std::vector<PlanRecord> plans;
    std::map<qint64, size_t> byId;
    QSqlQuery q = m_connection->exec(QStringLiteral("SELECT id, day, sent_at, sent_by, robot, plan FROM plan_history "
                                                    "WHERE home_id = ? ORDER BY sent_at, id"), {id});
    while (q.next()) {
        PlanRecord record;
        record.id = q.value(0).toLongLong();
        record.date = Date::parse(q.value(1).toString().toStdString()).value_or(Date{});
        record.sentAt = instant(q.value(2));
        record.sentBy = q.value(3).toString();
        record.robot = q.value(4).toString();
        record.plan = q.value(5).toString().toUtf8();
        byId[record.id] = plans.size();
        plans.push_back(std::move(record));
    }
    QSqlQuery r = m_connection->exec(QStringLiteral("SELECT r.plan_id, r.resident FROM plan_residents r JOIN plan_history p "
                                                    "ON p.id = r.plan_id WHERE p.home_id = ? ORDER BY r.plan_id, r.resident"), {id});
    while (r.next())
        plans[byId.at(r.value(0).toLongLong())].residents.push_back(r.value(1).toString().toStdString());
    q.finish();
    r.finish();
    snapshot.commit();
    return plans;
}

// ---- personal data ---------------------------------------------------------------------------

int Store::retentionDays() const
{
    bool ok = false;
    const int days = m_connection->scalar(QStringLiteral("SELECT value FROM musb_meta WHERE key = 'retention_days'"))
                         .toString()
                         .toInt(&ok);
    return ok ? days : kDefaultRetentionDays;
}

void Store::setRetentionDays(int days)
{
    if (days < 0 || days > kMaxRetentionDays)
        throw StoreError(StoreError::Kind::Invalid,
                         QStringLiteral("a retention of %1 days is out of range (0 … %2)").arg(days).arg(kMaxRetentionDays));
    Transaction transaction(*m_connection);
    QSqlQuery update = m_connection->exec(QStringLiteral("UPDATE musb_meta SET value = ? WHERE key = 'retention_days'"),
                                          {QString::number(days)});
    if (update.numRowsAffected() == 0)
        m_connection->exec(QStringLiteral("INSERT INTO musb_meta (key, value) VALUES ('retention_days', ?)"),
                           {QString::number(days)});
    transaction.commit();
}

Purged Store::purge(const QDateTime &now)
{
    const int days = retentionDays();
    const QString firstKept = dayText(firstKeptDay(now.date(), days));
    const qint64 firstKeptMs = now.toMSecsSinceEpoch() - days * kDayMs;
    // Look before writing: most opens have nothing to purge and should not take the write lock.
    const bool expired =
        !m_connection->scalar(QStringLiteral("SELECT 1 FROM detections WHERE day < ? LIMIT 1"), {firstKept}).isNull()
        || !m_connection->scalar(QStringLiteral("SELECT 1 FROM searches WHERE day < ? LIMIT 1"), {firstKept}).isNull()
        || !m_connection->scalar(QStringLiteral("SELECT 1 FROM plan_history WHERE sent_at < ? LIMIT 1"), {firstKeptMs}).isNull();
    if (!expired)
        return {};
    Transaction transaction(*m_connection);
    Purged purged;
    purged.detections = m_connection->exec(QStringLiteral("DELETE FROM detections WHERE day < ?"), {firstKept}).numRowsAffected();
    purged.searches = m_connection->exec(QStringLiteral("DELETE FROM searches WHERE day < ?"), {firstKept}).numRowsAffected();
    purged.plans = m_connection->exec(QStringLiteral("DELETE FROM plan_history WHERE sent_at < ?"), {firstKeptMs}).numRowsAffected();
    transaction.commit();
    return purged;
}

namespace {

/// Removes the resident's entries from homes.extra_other (members kept for owners not in the home).
void forgetOtherExtras(const Connection &c, qint64 id, const QString &resident)
{
    const QVariant column = c.scalar(QStringLiteral("SELECT extra_other FROM homes WHERE id = ?"), {id});
    if (column.isNull())
        return;
    QJsonObject other = QJsonDocument::fromJson(column.toString().toUtf8()).object();
    bool changed = false;
    for (const QString &scope : {QStringLiteral("resident"), QStringLiteral("schedule_item"), QStringLiteral("absence")}) {
        QJsonObject entries = other.value(scope).toObject();
        for (const QString &key : entries.keys())
            if (key == resident || key.startsWith(resident + u'#')) {
                entries.remove(key);
                changed = true;
            }
        if (entries.isEmpty())
            other.remove(scope);
        else
            other.insert(scope, entries);
    }
    if (changed)
        c.exec(QStringLiteral("UPDATE homes SET extra_other = ? WHERE id = ?"),
               {other.isEmpty() ? QVariant(QMetaType::fromType<QString>())
                                : QVariant(QString::fromUtf8(QJsonDocument(other).toJson(QJsonDocument::Compact))),
                id});
}

} // namespace

Forgotten Store::forget(const QString &home, const QString &resident)
{
    Transaction transaction(*m_connection);
    const qint64 id = homeId(home);
    const Connection &c = *m_connection;
    Forgotten gone;
    gone.resident = c.exec(QStringLiteral("DELETE FROM residents WHERE home_id = ? AND resident_key = ?"), {id, resident})
                        .numRowsAffected() > 0;
    gone.detections = c.exec(QStringLiteral("DELETE FROM detections WHERE home_id = ? AND resident = ?"), {id, resident})
                          .numRowsAffected();
    gone.learned = c.exec(QStringLiteral("DELETE FROM learned WHERE home_id = ? AND resident = ?"), {id, resident})
                       .numRowsAffected() > 0;
    gone.learned = c.exec(QStringLiteral("DELETE FROM learned_weekdays WHERE home_id = ? AND resident = ?"), {id, resident})
                       .numRowsAffected() > 0
                   || gone.learned;
    gone.plans = c.exec(QStringLiteral("DELETE FROM plan_history WHERE home_id = ? AND id IN "
                                       "(SELECT plan_id FROM plan_residents WHERE resident = ?)"),
                        {id, resident})
                     .numRowsAffected();
    if (!gone.resident && gone.detections == 0 && !gone.learned && gone.plans == 0)
        throw StoreError(StoreError::Kind::NotFound,
                         QStringLiteral("home \"%1\" has no resident \"%2\" and nothing about them").arg(home, resident));
    forgetOtherExtras(c, id, resident);
    if (gone.resident) // the home itself changed: other workstations must reload before saving
        c.exec(QStringLiteral("UPDATE homes SET row_version = row_version + 1, updated_by = ?, updated_at = ? WHERE id = ?"),
               {m_identity, QDateTime::currentMSecsSinceEpoch(), id});
    transaction.commit();
    return gone;
}

} // namespace musb::store
