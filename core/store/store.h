#pragma once
// The care home's database (SPEC §8): homes, residents and schedules, detections, the learned
// behaviour L_l and the history of plans sent, in SQLite or PostgreSQL through the same code.

#include "location.h"
#include "mapunderlay.h"

#include "document/homedocument.h"
#include "model/date.h"
#include "model/home.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace musb {
class LearnedBehaviour;
}

namespace musb::store {

class Connection;

/// A home as stored: the document, its row version and who saved it last, when.
struct StoredHome final
{
    doc::HomeDocument document;
    qint64 version = 0;
    QString updatedBy; ///< "user@host"
    QDateTime updatedAt;
};

/// One home of `musb db list`.
struct HomeSummary final
{
    QString name;
    qint64 version = 0;
    int regions = 0;
    int residents = 0;
    QString updatedBy;
    QDateTime updatedAt;
};

/// How to import a home.
struct ImportOptions final
{
    bool replace = false;            ///< overwrite a home of the same name (else: StoreError Exists)
    std::optional<MapUnderlay> map;  ///< the map files of HomeDocument::mapPath (else the document's own copy)
    /// Called after each row written, inside the transaction (a progress bar, or a test's hook).
    std::function<void(qsizetype done, qsizetype total)> progress;
};

/// One plan sent to the robot.
struct PlanRecord final
{
    qint64 id = 0;
    Date date;
    QDateTime sentAt;
    QString sentBy;
    QString robot;
    std::vector<std::string> residents; ///< whom it searched for
    QByteArray plan;                    ///< the plan's JSON as sent
};

/// What learn() did.
struct LearnOutcome final
{
    bool learned = false;  ///< false: the day had been learned before, nothing changed
    int detections = 0;    ///< the day's detections that counted
    int searches = 0;      ///< the day's searches by the robot that counted (SPEC §15)
    int missedLooks = 0;   ///< of them, per resident, the searches that did not see her
    int residents = 0;     ///< residents whose L_l changed (their all-days and weekday rows)
    QDateTime learnedAt;   ///< when the day was learned (now, or the earlier time)
    std::array<int, 7> daysSeen{}; ///< per weekday (Mon first), the days learned into its tables
    int minDays = 3;               ///< the home's learned_min_days: a weekday's tables from so many days
};

/// What purge() removed.
struct Purged final
{
    int detections = 0;
    int searches = 0;
    int plans = 0;
};

/// What forget() removed.
struct Forgotten final
{
    bool resident = false; ///< the resident (schedule, absences) was in the home
    int detections = 0;
    bool learned = false;  ///< they had a learned behaviour
    int plans = 0;
};

/// How to open a store.
struct OpenOptions final
{
    bool create = false;  ///< create the database (schema only) when the file is missing or empty
    QString identity;     ///< who saves, "user@host"; empty: this machine's user and host name
    bool purge = true;    ///< purge expired detections and plans on open
    /// Only reads will follow: no scan of the whole file for damage (SQLite reports damaged pages
    /// when it reads them), no purge, no switch to WAL — unless the schema must be upgraded.
    bool readOnly = false;
};

/// One open database. Each Store has its own connection: use one per thread (or process), never
/// share one between threads. Every method is one transaction and throws StoreError on failure.
class Store final
{
public:
    /// db: a file path or a postgresql:// URL. Creates or upgrades the schema as needed.
    explicit Store(const QString &db, const OpenOptions &options = {});
    explicit Store(const Location &location, const OpenOptions &options = {});
    ~Store();
    Store(const Store &) = delete;
    Store &operator=(const Store &) = delete;

    /// The default SQLite database in the user's data folder; on first use it is created and
    /// seeded with the home file seedHomeFile (if it loads).
    static std::unique_ptr<Store> openDefault(const QString &seedHomeFile, OpenOptions options = {});

    const Location &location() const;
    QString display() const;
    const QString &identity() const { return m_identity; }
    int schemaVersion() const;
    /// The schema version the database had when this Store opened it (0: it was created now).
    int openedVersion() const { return m_openedVersion; }

    // Homes. A home's name (musb.name) is its key.
    std::vector<HomeSummary> homes() const;
    bool hasHome(const QString &name) const;
    /// Stores a new home, or replaces one (options.replace); returns its row version.
    qint64 importHome(const doc::HomeDocument &document, const ImportOptions &options = {});
    /// The home with its map (HomeDocument::map), if one is stored.
    StoredHome loadHome(const QString &name) const;
    std::optional<MapUnderlay> mapUnderlay(const QString &name) const;
    /// Saves the home loaded as version baseVersion under storedName (document may rename it).
    /// Throws ConflictError when someone saved it since; returns the new version.
    qint64 saveHome(const QString &storedName, const doc::HomeDocument &document, qint64 baseVersion);
    void removeHome(const QString &name);

    // Detections and the learned behaviour (Eq. 5–6).
    /// Appends detections of date; each names a resident and a region of the home, and date is
    /// not older than the retention (it would be purged at once).
    void addDetections(const QString &home, const Date &date, const std::vector<Detection> &detections);
    /// Removes one detection of date equal to detection (resident, region, time and source);
    /// false if the day holds none.
    bool removeDetection(const QString &home, const Date &date, const Detection &detection);
    /// The day's detections, oldest first (L_lkr takes the newest with t_d ≤ t).
    std::vector<Detection> detections(const QString &home, const Date &date) const;
    /// Appends the robot's searches of date (SPEC §15); each names a region of the home and lies
    /// inside the day, its end not before its start, and date is not older than the retention.
    void addSearches(const QString &home, const Date &date, const std::vector<RegionSearch> &searches);
    /// The day's searches by the robot, by their start.
    std::vector<RegionSearch> searches(const QString &home, const Date &date) const;
    /// L_l for planning over home's regions (home: the stored one, as loadHome() gives it).
    LearnedBehaviour learnedBehaviour(const QString &name, const Home &home) const;
    /// Updates L_l from date's detections and the robot's searches that missed each resident
    /// (SPEC §15) with the home's α, once per day.
    LearnOutcome learn(const QString &home, const Date &date);

    // Plans sent to the robot.
    qint64 recordPlan(const QString &home, const Date &date, const std::vector<std::string> &residents,
                      const QByteArray &planJson, const QString &robot);
    std::vector<PlanRecord> plans(const QString &home) const;

    // Personal data (SPEC §8).
    int retentionDays() const;
    void setRetentionDays(int days);
    /// Removes detections of days before (today − retention) and plans sent before now − retention.
    Purged purge(const QDateTime &now = QDateTime::currentDateTime());
    /// Removes everything about one resident of a home: the resident with their schedule and
    /// absences, their detections, L_l and the plans that searched for them.
    Forgotten forget(const QString &home, const QString &resident);

private:
    qint64 homeId(const QString &name) const;
    /// Throws Invalid when date is older than the retention: what of it would be purged at once.
    void requireKept(const Date &date, const char *what) const;
    void open(const OpenOptions &options);

    std::unique_ptr<Connection> m_connection;
    QString m_identity;
    int m_openedVersion = 0;
};

/// This machine's "user@host", the default identity of a Store.
QString defaultIdentity();

} // namespace musb::store
