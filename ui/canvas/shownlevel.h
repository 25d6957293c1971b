#pragma once
// Which level of a building a feature is on, as the studio draws and edits it (SPEC §14).

#include "model/home.h"

#include <algorithm>
#include <string>

namespace musb::ui {

/// The index of the level a feature names; an unknown id counts as the first level, where the
/// Problems panel names it to be fixed.
inline int levelOf(const musb::Home &home, const std::string &level)
{
    return std::max(0, home.levelIndex(level));
}

/// Whether a room, door or stop naming `level` is on the level the studio shows (`current`).
inline bool shownLevel(const musb::Home &home, const std::string &level, int current)
{
    return levelOf(home, level) == current;
}

/// The id new rooms and doors on level `current` get: empty for a home without levels (one
/// level, whose file stays as it was).
inline std::string levelIdFor(const musb::Home &home, int current)
{
    return home.levels.empty() ? std::string() : home.levels.at(static_cast<size_t>(current)).id;
}

} // namespace musb::ui
