#include "model/homecompare.h"

#include <sstream>

namespace musb {

namespace {

/// Collects the first difference; every check after it is a no-op.
class Comparer final
{
public:
    std::optional<std::string> result() const { return m_diff; }

    template<typename T>
    void same(const std::string &what, const T &a, const T &b)
    {
        if (m_diff || a == b)
            return;
        std::ostringstream s;
        s.precision(17);
        s << what << ": " << printable(a) << " vs " << printable(b);
        m_diff = s.str();
    }
    bool differs() const { return m_diff.has_value(); }

    void classes(const Home &a, const Home &b)
    {
        same("number of room classes", a.classes.size(), b.classes.size());
        for (size_t i = 0; !differs() && i < a.classes.size(); ++i) {
            const RoomClass &x = a.classes[i], &y = b.classes[i];
            const std::string w = "room class " + std::to_string(i) + " ";
            same(w + "id", x.id, y.id);
            same(w + x.id + " name", x.name, y.name);
            same(w + x.id + " spare_time_weight", x.spareTimeWeight, y.spareTimeWeight);
            same(w + x.id + " private", x.isPrivate, y.isPrivate);
            same(w + x.id + " color", x.color, y.color);
        }
    }

    void parameters(const Parameters &x, const Parameters &y)
    {
        same("dt", x.dt, y.dt);
        same("analyzer_dt", x.analyzerDt, y.analyzerDt);
        same("learned_slot", x.learnedSlot, y.learnedSlot);
        same("p_a", x.pA, y.pA);
        same("a", x.a, y.a);
        same("b", x.b, y.b);
        same("gamma", x.gamma, y.gamma);
        same("alpha", x.alpha, y.alpha);
        same("cooldown", x.cooldown, y.cooldown);
        same("learned_min_days", x.learnedMinDays, y.learnedMinDays);
        same("search_seconds_per_m2", x.searchSecondsPerM2, y.searchSecondsPerM2);
        same("robot speed", x.robotSpeed, y.robotSpeed);
        same("sensing_range", x.sensingRange, y.sensingRange);
        same("h_drives", x.hDrives, y.hDrives);
        same("search_detect_prob", x.searchDetectProb, y.searchDetectProb);
        same("dwell_minutes", x.dwellMinutes, y.dwellMinutes);
    }

    void ring(const std::string &w, const Ring &x, const Ring &y)
    {
        same(w + " number of points", x.size(), y.size());
        for (size_t i = 0; !differs() && i < x.size(); ++i) {
            same(w + " point " + std::to_string(i) + " x", x[i].x(), y[i].x());
            same(w + " point " + std::to_string(i) + " y", x[i].y(), y[i].y());
        }
    }

    /// Two lists of items with ids: their lengths, then item by item its id and what each(w, x, y)
    /// compares, w naming the item ("region lounge").
    template<typename T, typename Each>
    void items(const std::string &kind, const std::vector<T> &a, const std::vector<T> &b, Each each)
    {
        same("number of " + kind + "s", a.size(), b.size());
        for (size_t i = 0; !differs() && i < a.size(); ++i) {
            same(kind + " " + std::to_string(i) + " id", a[i].id, b[i].id);
            each(kind + " " + a[i].id, a[i], b[i]);
        }
    }

    void regions(const Home &a, const Home &b)
    {
        items("region", a.regions, b.regions, [this](const std::string &w, const Region &x, const Region &y) {
            same(w + " name", x.name, y.name);
            same(w + " class", x.classId, y.classId);
            same(w + " level", x.level, y.level);
            same(w + " robot_allowed", x.robotAllowed, y.robotAllowed);
            ring(w + " outer ring", x.polygon.outer(), y.polygon.outer());
            same(w + " number of holes", x.polygon.inners().size(), y.polygon.inners().size());
            same(w + " number of robot_quiet windows", x.robotQuiet.size(), y.robotQuiet.size());
            for (size_t k = 0; !differs() && k < x.robotQuiet.size(); ++k) {
                same(w + " robot_quiet start", x.robotQuiet[k].start, y.robotQuiet[k].start);
                same(w + " robot_quiet end", x.robotQuiet[k].end, y.robotQuiet[k].end);
            }
        });
    }

    void doorways(const Home &a, const Home &b)
    {
        items("doorway", a.doorways, b.doorways, [this](const std::string &w, const Doorway &x, const Doorway &y) {
            same(w + " between[0]", x.between[0], y.between[0]);
            same(w + " between[1]", x.between[1], y.between[1]);
            same(w + " level", x.level, y.level);
            same(w + " closed", x.closed, y.closed);
            same(w + " a.x", x.a.x(), y.a.x());
            same(w + " a.y", x.a.y(), y.a.y());
            same(w + " b.x", x.b.x(), y.b.x());
            same(w + " b.y", x.b.y(), y.b.y());
        });
    }

    void levels(const Home &a, const Home &b)
    {
        items("level", a.levels, b.levels, [this](const std::string &w, const Level &x, const Level &y) {
            same(w + " name", x.name, y.name);
            same(w + " elevation", x.elevation, y.elevation);
            same(w + " map", x.map, y.map);
        });
    }

    void windows(const std::string &w, const std::vector<TimeWindow> &x, const std::vector<TimeWindow> &y)
    {
        same("number of " + w + " windows", x.size(), y.size());
        for (size_t k = 0; !differs() && k < x.size(); ++k) {
            same(w + " " + std::to_string(k) + " start", x[k].start, y[k].start);
            same(w + " " + std::to_string(k) + " end", x[k].end, y[k].end);
        }
    }

    void connectors(const Home &a, const Home &b)
    {
        items("connector", a.connectors, b.connectors, [this](const std::string &w, const Connector &x, const Connector &y) {
            same(w + " name", x.name, y.name);
            same(w + " kind", static_cast<int>(x.kind), static_cast<int>(y.kind));
            same(w + " number of stops", x.stops.size(), y.stops.size());
            for (size_t k = 0; !differs() && k < x.stops.size(); ++k) {
                const std::string v = w + " stop " + std::to_string(k);
                same(v + " level", x.stops[k].level, y.stops[k].level);
                same(v + " region", x.stops[k].region, y.stops[k].region);
                same(v + " door x", x.stops[k].door.x(), y.stops[k].door.x());
                same(v + " door y", x.stops[k].door.y(), y.stops[k].door.y());
            }
            same(w + " ride_seconds_per_level", x.rideSecondsPerLevel, y.rideSecondsPerLevel);
            same(w + " door_seconds", x.doorSeconds, y.doorSeconds);
            same(w + " mean_wait_seconds", x.meanWaitSeconds, y.meanWaitSeconds);
            same(w + " robot_allowed", x.robotAllowed, y.robotAllowed);
            windows(w + " out_of_service", x.outOfService, y.outOfService);
            same(w + " seconds", x.seconds, y.seconds);
        });
    }

    void item(const std::string &w, const ScheduleItem &x, const ScheduleItem &y)
    {
        same(w + " start", x.start, y.start);
        same(w + " end", x.end, y.end);
        same(w + " region", x.region, y.region);
        same(w + " available", x.available, y.available);
        same(w + " title", x.title, y.title);
        same(w + " days", x.days.size(), y.days.size());
        for (size_t d = 0; !differs() && d < x.days.size(); ++d)
            same(w + " day " + std::to_string(d), static_cast<int>(x.days[d]), static_cast<int>(y.days[d]));
        same(w + " has date", x.date.has_value(), y.date.has_value());
        if (!differs() && x.date)
            same(w + " date", x.date->toString(), y.date->toString());
    }

    void residents(const Home &a, const Home &b)
    {
        items("resident", a.residents, b.residents, [this](const std::string &w, const Resident &x, const Resident &y) {
            same(w + " name", x.name, y.name);
            same(w + " room", x.room, y.room);
            same(w + " speed", x.speed, y.speed);
            same(w + " stairs", x.stairs, y.stairs);
            same(w + " number of schedule items", x.schedule.size(), y.schedule.size());
            for (size_t k = 0; !differs() && k < x.schedule.size(); ++k)
                item(w + " schedule item " + std::to_string(k), x.schedule[k], y.schedule[k]);
            same(w + " number of absences", x.absent.size(), y.absent.size());
            for (size_t k = 0; !differs() && k < x.absent.size(); ++k) {
                const std::string v = w + " absence " + std::to_string(k);
                same(v + " from", x.absent[k].from.toString(), y.absent[k].from.toString());
                same(v + " to", x.absent[k].to.toString(), y.absent[k].to.toString());
                same(v + " reason", x.absent[k].reason, y.absent[k].reason);
            }
        });
    }

private:
    template<typename T>
    static const T &printable(const T &v) { return v; }
    static int printable(bool v) { return v ? 1 : 0; }

    std::optional<std::string> m_diff;
};

} // namespace

std::optional<std::string> homeDifference(const Home &a, const Home &b)
{
    Comparer c;
    c.same("name", a.name, b.name);
    c.same("own_room_weight", a.ownRoomWeight, b.ownRoomWeight);
    c.same("robot start_region", a.robotStartRegion, b.robotStartRegion);
    c.parameters(a.params, b.params);
    c.classes(a, b);
    c.levels(a, b);
    c.regions(a, b);
    c.doorways(a, b);
    c.connectors(a, b);
    c.residents(a, b);
    return c.result();
}

} // namespace musb
