#pragma once
// The checks of SPEC §14 that validate() runs on homes of several levels: levels, lifts, stairs.

#include "model/home.h"
#include "model/issue.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace musb::levelchecks {

/// The level index of each region (its level, or the first for none; -1: a level the home lacks).
std::vector<int> regionLevels(const Home &home);

/// Adds every connector's stops to the region graph as edges: for residents every lift and
/// staircase, for the robot only the lifts it may ride (it never takes stairs).
void addConnectorEdges(const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                       std::vector<std::vector<int>> &adjacency, bool robot);

/// Level ids (unique, non-empty) and the levels that regions and doorways name; one error each.
void checkLevels(const Home &home, Issues &issues);

/// A doorway joins two regions (named: their indices) of its own level: one error if it does not.
/// False then, or when the doorway's level is unknown (checkLevels reports it).
bool checkDoorwayLevels(const Home &home, const std::vector<int> &levelOf, const Doorway &door,
                        const std::vector<int> &named, Issues &issues);

/// Each lift and staircase: its stops (levels, regions, doors within 0.5 m of them) and times.
/// rings[r] are region r's open corners, empty where its geometry is unusable.
void checkConnectors(const Home &home, const std::unordered_map<std::string, int> &regionIndex,
                     const std::vector<std::vector<Point>> &rings, Issues &issues);

/// A warning for each level none of whose regions the robot reaches from its start region
/// (reached[r]: region r is), and for a level without regions.
void warnUnreachableLevels(const Home &home, const std::vector<int> &levelOf, const std::vector<bool> &reached,
                           Issues &issues);

} // namespace musb::levelchecks
