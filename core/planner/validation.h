#pragma once
// Validation of a whole Home (SPEC §3–§4): every fault and warning at once, each naming its feature.

#include "home.h"
#include "issue.h"

namespace musb {

/// Checks geometry, doorways, classes, residents, schedules (for every date pattern they use),
/// parameters. Errors make the home unusable for planning; warnings do not.
Issues validate(const Home &home);

} // namespace musb
