#pragma once
// Generated homes: the replica of the paper's Fig. 1 (the default home) and synthetic homes of
// any size, each with classes, doorways, residents and generated schedules (deterministic).

#include "model/home.h"

#include <cstdint>

namespace musb {

/// The default home (paper Fig. 1, SPEC §5 Table 1 weights): one L-shaped floor with 25 private
/// rooms, dining hall, games and TV rooms, garden, nurse station, family visit room, two shower
/// rooms and corridor segments; residents r01..r25 in p01..p25 with schedules drawn from seed.
Home generateDefaultHome(std::uint64_t seed = 1);

/// A valid synthetic home of `rooms` private rooms (at least 1): a grid of corridor wings with
/// private rooms on both sides, spines and a main corridor joining them, and one of each common
/// room; one resident per private room with generated schedules.
Home generateSyntheticHome(int rooms, std::uint64_t seed = 1);

/// A care home on `floors` storeys (at least 2; SPEC §14): common rooms on the ground floor, 20
/// private rooms and a lounge on each floor above, two lifts (lift B out of service 10:00–11:00)
/// and a flight of stairs between each two floors; one resident per private room, every third
/// without stairs.
Home generateBuildingHome(int floors = 3, std::uint64_t seed = 1);

/// The room classes of the default home (SPEC §5: Table 1, with the 0.2 split over six classes).
std::vector<RoomClass> defaultRoomClasses();

} // namespace musb
