#pragma once
// Member-by-member comparison of two Homes, for round-trip checks (file, database).

#include "model/home.h"

#include <optional>
#include <string>

namespace musb {

/// The first member in which a and b differ ("region p03: polygon point 2: x 1.5 vs 1.25"),
/// or nullopt if they are equal; numbers are compared exactly.
std::optional<std::string> homeDifference(const Home &a, const Home &b);

} // namespace musb
