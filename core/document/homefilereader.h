#pragma once
// The parser of home files (SPEC §9): JSON → HomeDocument, collecting every fault on the way.

#include "document/homefile.h"
#include "model/issuetext.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <functional>
#include <optional>

namespace musb::doc {

/// Reads one home file's JSON; each fault becomes an Issue naming its feature, and reading goes on
/// past it (the faulty member is skipped) so that one pass reports everything.
class HomeFileReader final
{
public:
    LoadResult read(const QByteArray &json);

private:
    /// Where a member lives, for messages: the feature (region, resident, class or member path)
    /// and the object's description that a fault's message begins with: a template ("region %1",
    /// "resident %1, schedule item %2") or a member path as words ("musb.robot").
    struct Context final
    {
        QString feature;
        IssueArg object;
    };
    /// A context whose object is a member path or a name from the file, as it is.
    static Context at(const QString &feature, const QString &object);

    bool readTop(const QJsonObject &top);
    bool readMusb(const QJsonObject &musb);
    void readClasses(const QJsonValue &value);
    /// Each object of `member` (an array) with a non-empty "id": read(id, object, context); a
    /// member that is no array, an item that is no object or has no id is a fault and skipped.
    /// what is the template of what member must be ("an array"); noun the template that names an
    /// item by its id in messages ("room class %1", "level %1").
    using IdentifiedReader = std::function<void(const QString &id, const QJsonObject &o, const Context &c)>;
    void readIdentified(const QJsonValue &value, const QString &member, const char *what, const char *noun,
                        const IdentifiedReader &read);
    void readRobot(const QJsonObject &robot);
    void readParameters(const QJsonObject &params);
    void readFeatures(const QJsonArray &features);
    void readFeature(const QJsonObject &feature, qsizetype index);
    void readRegion(const QString &id, const QJsonObject &feature, const QJsonObject &props);
    void readDoorway(const QString &id, const QJsonObject &feature, const QJsonObject &props);
    // Levels, lifts and stairs (SPEC §14), in homefilelevels.cpp.
    void readLevels(const QJsonValue &value);
    void readConnector(const QString &id, const QJsonObject &feature, const QJsonObject &props, Connector::Kind kind);
    void readStops(Connector &connector, const Context &c, const QJsonArray &stops);
    std::optional<std::vector<Point>> readDoors(const Context &c, const QJsonObject &geometry, Connector::Kind kind);
    std::optional<Polygon> readPolygon(const Context &c, const QJsonObject &geometry);
    std::optional<std::pair<Point, Point>> readSegment(const Context &c, const QJsonObject &geometry);
    std::optional<Point> readPosition(const Context &c, const QJsonValue &v, const IssueText &what);
    /// A list of {start, end} windows of a region ("robot_quiet") or a lift ("out_of_service"),
    /// with their unknown members kept under "owner-id#index"; owner is the template that names
    /// the region or lift ("region %1").
    void readWindows(const char *owner, const char *member, const std::string &ownerId, const QJsonValue &value,
                     QHash<QString, QJsonObject> &extras, std::vector<TimeWindow> &windows);
    void readResidents(const QJsonValue &value);
    void readResident(const QJsonObject &o, qsizetype index);
    void readScheduleItem(Resident &p, const QJsonObject &o, qsizetype index);
    void readAbsence(Resident &p, const QJsonObject &o, qsizetype index);

    // Typed members: absent → nullopt silently; present with the wrong type → nullopt and a fault.
    std::optional<QString> string(const Context &c, const QJsonObject &o, const char *key);
    std::optional<double> number(const Context &c, const QJsonObject &o, const char *key);
    std::optional<bool> boolean(const Context &c, const QJsonObject &o, const char *key);
    std::optional<QJsonArray> array(const Context &c, const QJsonObject &o, const char *key);
    std::optional<QJsonObject> object(const Context &c, const QJsonObject &o, const char *key);
    std::optional<Seconds> time(const Context &c, const QJsonObject &o, const char *key, bool required);
    std::optional<Date> date(const Context &c, const QJsonObject &o, const char *key, bool required);
    /// A required member that is missing: one fault.
    void missing(const Context &c, const char *key);
    /// expected is a template: "a string", "true or false", …
    void wrongType(const Context &c, const char *key, const char *expected, const QJsonValue &v);

    void fault(const QString &feature, IssueText message);
    /// The message after the context's object: "region "hall": …".
    void fault(const Context &c, IssueText message);

    HomeDocument m_doc;
    Issues m_issues;
};

/// A coordinate at the file's precision: 6 decimals (a micrometre). Applied on reading and on
/// writing, so that a home read from any file equals the one read back after saving it.
double fileCoordinate(double v);

/// "a string", "a number", "an array", … — for messages.
QString describeJsonType(const QJsonValue &v);

/// "the file is 65.0 MiB; home files over 64 MiB are refused".
IssueText fileTooLarge(qint64 bytes);

} // namespace musb::doc
