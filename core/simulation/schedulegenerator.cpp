#include "simulation/schedulegenerator.h"

#include <algorithm>
#include <array>
#include <limits>
#include <cctype>
#include <random>
#include <string>
#include <string_view>

namespace musb {

namespace {

constexpr Seconds kMinute = 60;
constexpr Seconds kHour = 3600;
constexpr Seconds kDayStart = 7 * kHour;            ///< appointments inside 07:00–21:30
constexpr Seconds kDayEnd = 21 * kHour + 30 * kMinute;
constexpr Seconds kActivityStart = 9 * kHour;       ///< the activity inside 09:00–21:00
constexpr Seconds kActivityEnd = 21 * kHour;
constexpr Seconds kWalkGap = 10 * kMinute;          ///< time to walk between non-meal items
constexpr Seconds kGrid = 5 * kMinute;              ///< items start and end on 5-minute marks

/// Uniform draws whose results do not depend on the standard library (std's distributions do).
class Draw final
{
public:
    explicit Draw(std::uint64_t seed) : m_engine(seed) {}

    /// Uniform in [0, n), n > 0, by rejection.
    std::uint64_t below(std::uint64_t n)
    {
        const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                    std::numeric_limits<std::uint64_t>::max() % n;
        std::uint64_t x;
        do
            x = m_engine();
        while (x >= limit);
        return x % n;
    }
    int between(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo + 1))); }
    double unit() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    bool chance(double p) { return unit() < p; }
    template<typename T>
    const T &pick(const std::vector<T> &v) { return v[static_cast<size_t>(below(v.size()))]; }
    template<typename T>
    void shuffle(std::vector<T> &v)
    {
        for (size_t i = v.size(); i > 1; --i)
            std::swap(v[i - 1], v[static_cast<size_t>(below(i))]);
    }

private:
    std::mt19937_64 m_engine;
};

std::string lower(std::string s)
{
    for (char &c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool mentions(const std::string &text, std::initializer_list<std::string_view> words)
{
    const std::string t = lower(text);
    return std::any_of(words.begin(), words.end(),
                       [&](std::string_view w) { return t.find(w) != std::string::npos; });
}

/// The regions of a home grouped by what residents do there.
struct Places final
{
    std::vector<std::string> dining, common, garden, shower, nurse, visit, other;

    explicit Places(const Home &home)
    {
        for (const Region &r : home.regions) {
            const RoomClass *c = home.findClass(r.classId);
            if (c && c->isPrivate)
                continue;
            const std::string cls = r.classId + " " + (c ? c->name : std::string());
            if (mentions(cls, {"corridor", "hall way", "hallway"}) && !mentions(cls, {"dining"}))
                continue;
            bucket(cls, r.id + " " + r.name).push_back(r.id);
        }
    }

    /// Activity rooms: common rooms and the garden, else anything but corridors and private rooms.
    std::vector<std::string> activityRooms() const
    {
        std::vector<std::string> v = common;
        v.insert(v.end(), garden.begin(), garden.end());
        if (v.empty())
            v = other;
        if (v.empty())
            v = dining;
        return v;
    }

private:
    std::vector<std::string> &bucket(const std::string &cls, const std::string &region)
    {
        for (const std::string &text : {cls, region}) {
            if (mentions(text, {"dining", "restaurant", "cafeteria"}))
                return dining;
            if (mentions(text, {"garden", "terrace", "patio", "outdoor"}))
                return garden;
            if (mentions(text, {"shower", "bath"}))
                return shower;
            if (mentions(text, {"nurse", "medical", "treatment", "doctor"}))
                return nurse;
            if (mentions(text, {"visit", "family"}))
                return visit;
            if (mentions(text, {"common", "lounge", "games", "tv", "living", "activity"}))
                return common;
        }
        return other;
    }
};

/// One kind of appointment during which a resident must not be disturbed.
struct AppointmentKind final
{
    const char *title;
    enum Where { Own, Shower, Nurse, Visit } where;
    int minMinutes, maxMinutes;
    Seconds earliest, latest; ///< the preferred window; the whole day if it does not fit
};

constexpr std::array<AppointmentKind, 8> kAppointments{{
    {"Doctor's visit", AppointmentKind::Nurse, 20, 40, 9 * kHour, 17 * kHour + 30 * kMinute},
    {"Shower", AppointmentKind::Shower, 20, 45, kDayStart, 12 * kHour},
    {"Physiotherapy", AppointmentKind::Nurse, 30, 60, 9 * kHour, 17 * kHour + 30 * kMinute},
    {"Hairdresser", AppointmentKind::Shower, 30, 60, 9 * kHour, 17 * kHour},
    {"Family visit", AppointmentKind::Visit, 45, 90, 10 * kHour, kDayEnd},
    {"Nap", AppointmentKind::Own, 30, 90, 13 * kHour, 16 * kHour + 30 * kMinute},
    {"Medication and wound care", AppointmentKind::Nurse, 20, 30, kDayStart, kDayEnd},
    {"Phone call with family", AppointmentKind::Own, 20, 30, 10 * kHour, kDayEnd},
}};

struct ActivityKind final
{
    const char *title;
    enum Where { Garden, Games, Tv, Common } where;
};

constexpr std::array<ActivityKind, 10> kActivities{{
    {"Walk in the garden", ActivityKind::Garden},
    {"Gardening club", ActivityKind::Garden},
    {"Card games", ActivityKind::Games},
    {"Board games", ActivityKind::Games},
    {"Memory training", ActivityKind::Games},
    {"Film afternoon", ActivityKind::Tv},
    {"News and coffee", ActivityKind::Tv},
    {"Reading circle", ActivityKind::Common},
    {"Knitting circle", ActivityKind::Common},
    {"Music group", ActivityKind::Common},
}};

constexpr std::array<const char *, 48> kFirstNames{
    "Alice", "Bernard", "Clara", "Dieter", "Edith", "Frank", "Gisela", "Harold", "Irene", "Josef",
    "Karin", "Ludwig", "Margaret", "Norbert", "Olga", "Paul", "Renate", "Samuel", "Theresa", "Ulrich",
    "Vera", "Walter", "Yvonne", "Albert", "Brigitte", "Charles", "Dorothy", "Ernst", "Florence",
    "Gerhard", "Helen", "Ingrid", "Jacob", "Klaus", "Lotte", "Martha", "Otto", "Peggy", "Rudolf",
    "Sylvia", "Thomas", "Ursula", "Victor", "Wilma", "Agnes", "Bruno", "Elsie", "Henry"};

constexpr std::array<const char *, 32> kSurnames{
    "Becker", "Schmidt", "Taylor", "Nguyen", "Wagner", "Moreau", "Fischer", "Rossi", "Keller",
    "Brown", "Hoffmann", "Lambert", "Meyer", "Novak", "Olsen", "Peters", "Quinn", "Richter",
    "Santos", "Turner", "Vogel", "Walsh", "Zimmer", "Adler", "Baker", "Collins", "Dubois",
    "Evans", "Fuchs", "Garcia", "Hughes", "Jansen"};

std::vector<std::string> residentNames(size_t count, Draw &draw)
{
    std::vector<std::string> names;
    for (const char *first : kFirstNames)
        for (const char *last : kSurnames)
            names.push_back(std::string(first) + " " + last);
    draw.shuffle(names);
    const size_t unique = names.size();
    for (size_t i = unique; i < count; ++i) // more residents than names: number the repeats
        names.push_back(names[i % unique] + " (" + std::to_string(i / unique + 1) + ")");
    names.resize(count);
    return names;
}

std::string residentId(size_t number, size_t count)
{
    const size_t width = std::max<size_t>(2, std::to_string(count).size());
    std::string digits = std::to_string(number);
    if (digits.size() < width)
        digits.insert(0, width - digits.size(), '0');
    return "r" + digits;
}

std::vector<Resident> newResidents(const Home &home, Draw &draw)
{
    std::vector<const Region *> rooms;
    for (const Region &r : home.regions)
        if (const RoomClass *c = home.findClass(r.classId); c && c->isPrivate)
            rooms.push_back(&r);
    const std::vector<std::string> names = residentNames(rooms.size(), draw);
    std::vector<Resident> residents;
    for (size_t i = 0; i < rooms.size(); ++i) {
        Resident p;
        p.id = residentId(i + 1, rooms.size());
        p.name = names[i];
        p.room = rooms[i]->id;
        residents.push_back(std::move(p));
    }
    return residents;
}

/// One resident's day as it is being filled.
class Day final
{
public:
    Day(const Resident &resident, const Places &places, Draw &draw)
        : m_resident(resident), m_places(places), m_draw(draw)
    {}

    std::vector<ScheduleItem> build()
    {
        meals();
        activity();
        appointments();
        std::sort(m_items.begin(), m_items.end(),
                  [](const ScheduleItem &a, const ScheduleItem &b) { return a.start < b.start; });
        return m_items;
    }

private:
    void meals()
    {
        const std::vector<std::string> &halls = m_places.dining.empty() ? m_places.activityRooms()
                                                                        : m_places.dining;
        const std::string hall = halls.empty() ? m_resident.room : m_draw.pick(halls);
        add(8 * kHour, 9 * kHour, hall, true, "Breakfast");
        add(12 * kHour, 13 * kHour, hall, true, "Lunch");
        add(18 * kHour, 19 * kHour, hall, true, "Dinner");
    }

    /// One hour, available. Four in ten take place in the early afternoon (13:30–16:00, the
    /// window of the paper's experiments), mostly in the garden or the games room.
    void activity()
    {
        const bool afternoon = m_draw.chance(0.4);
        const ActivityKind kind = pickActivity(afternoon);
        const std::string where = activityRegion(kind);
        const Seconds lo = afternoon ? 13 * kHour + 30 * kMinute : kActivityStart;
        const Seconds hi = afternoon ? 16 * kHour : kActivityEnd;
        if (!place(kHour, lo, hi, where, true, kind.title))
            place(kHour, kActivityStart, kActivityEnd, where, true, kind.title);
    }

    ActivityKind pickActivity(bool afternoon)
    {
        if (!afternoon)
            return kActivities[static_cast<size_t>(m_draw.below(kActivities.size()))];
        // Afternoon: garden 45 %, games room 35 %, TV or another common room 20 %.
        const double u = m_draw.unit();
        const ActivityKind::Where w = u < 0.45 ? ActivityKind::Garden
                                      : u < 0.8 ? ActivityKind::Games
                                                : (m_draw.chance(0.5) ? ActivityKind::Tv : ActivityKind::Common);
        std::vector<ActivityKind> fitting;
        for (const ActivityKind &k : kActivities)
            if (k.where == w)
                fitting.push_back(k);
        return m_draw.pick(fitting);
    }

    std::string activityRegion(const ActivityKind &kind)
    {
        const std::vector<std::string> all = m_places.activityRooms();
        std::vector<std::string> fitting;
        const auto named = [&](std::initializer_list<std::string_view> words) {
            for (const std::string &id : m_places.common)
                if (mentions(id, words))
                    fitting.push_back(id);
        };
        switch (kind.where) {
        case ActivityKind::Garden: fitting = m_places.garden; break;
        case ActivityKind::Games: named({"game"}); break;
        case ActivityKind::Tv: named({"tv", "television"}); break;
        case ActivityKind::Common: fitting = m_places.common; break;
        }
        if (fitting.empty())
            fitting = all;
        return fitting.empty() ? m_resident.room : m_draw.pick(fitting);
    }

    /// 2–4 appointments of different kinds, each at a free time of its preferred window.
    void appointments()
    {
        std::vector<size_t> kinds(kAppointments.size());
        for (size_t i = 0; i < kinds.size(); ++i)
            kinds[i] = i;
        m_draw.shuffle(kinds);
        const int wanted = m_draw.between(2, 4);
        int placed = 0;
        for (size_t k : kinds) {
            if (placed == wanted)
                break;
            const AppointmentKind &a = kAppointments[k];
            const Seconds minutes = m_draw.between(a.minMinutes / 5, a.maxMinutes / 5) * kGrid;
            const std::string where = appointmentRegion(a);
            if (place(minutes, a.earliest, a.latest, where, false, a.title) ||
                place(minutes, kDayStart, kDayEnd, where, false, a.title))
                ++placed;
        }
    }

    std::string appointmentRegion(const AppointmentKind &a)
    {
        const std::vector<std::string> *rooms = nullptr;
        switch (a.where) {
        case AppointmentKind::Own: break;
        case AppointmentKind::Shower: rooms = &m_places.shower; break;
        case AppointmentKind::Nurse: rooms = &m_places.nurse; break;
        case AppointmentKind::Visit: rooms = m_places.visit.empty() ? &m_places.common : &m_places.visit; break;
        }
        return rooms && !rooms->empty() ? m_draw.pick(*rooms) : m_resident.room;
    }

    /// Puts an item of `length` at a random 5-minute mark inside [lo, hi] where it keeps the
    /// walking gap to every other item; false if there is none.
    bool place(Seconds length, Seconds lo, Seconds hi, const std::string &region, bool available,
               const char *title)
    {
        std::vector<Seconds> starts;
        for (Seconds s = lo; s + length <= hi; s += kGrid)
            if (isFree(s, s + length))
                starts.push_back(s);
        if (starts.empty())
            return false;
        const Seconds s = m_draw.pick(starts);
        add(s, s + length, region, available, title);
        return true;
    }

    bool isFree(Seconds start, Seconds end) const
    {
        return std::none_of(m_items.begin(), m_items.end(), [&](const ScheduleItem &i) {
            return start < i.end + kWalkGap && i.start < end + kWalkGap;
        });
    }

    void add(Seconds start, Seconds end, const std::string &region, bool available, const char *title)
    {
        ScheduleItem item;
        item.start = start;
        item.end = end;
        item.region = region;
        item.available = available;
        item.title = title;
        m_items.push_back(std::move(item));
    }

    const Resident &m_resident;
    const Places &m_places;
    Draw &m_draw;
    std::vector<ScheduleItem> m_items;
};

} // namespace

std::vector<Resident> generateSchedules(const Home &home, const ScheduleGeneratorOptions &options)
{
    Draw draw(options.seed);
    std::vector<Resident> residents = home.residents;
    if (residents.empty() && options.createResidents)
        residents = newResidents(home, draw);
    const Places places(home);
    for (Resident &p : residents)
        p.schedule = Day(p, places, draw).build();
    return residents;
}

} // namespace musb
