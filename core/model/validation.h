#pragma once
// Validation of a whole Home (SPEC §3–§4): every fault and warning at once, each naming its feature.

#include "model/home.h"
#include "model/issue.h"

namespace musb {

// Limits of one home (SPEC §9: bad input never crashes nor hangs). Beyond a size limit the home
// gets one error and the checks whose cost grows with its size are skipped.
constexpr size_t kMaxPolygonVertices = 10000; ///< distinct corners of one region
constexpr size_t kMaxRegions = 5000;
constexpr size_t kMaxResidents = 2000;
constexpr Real kMaxCoordinate = 1e5; ///< metres from the origin (100 km): beyond, areas lose precision

/// Checks geometry, doorways, classes, residents, schedules (for every date pattern they use),
/// parameters. Errors make the home unusable for planning; warnings do not.
Issues validate(const Home &home);

} // namespace musb
