#pragma once
// Which level of a building the studio draws and lets one edit (SPEC §14).

#include "model/home.h"

#include <string>

namespace musb::ui {

/// Whether the studio shows this level's rooms and doors: a building's first level until the
/// studio learns levels; what names an unknown level is shown there too, to be fixed.
inline bool shownLevel(const musb::Home &home, const std::string &level)
{
    return home.levelIndex(level) <= 0;
}

} // namespace musb::ui
