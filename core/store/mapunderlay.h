#pragma once
// The map underlay as the store keeps it: the document layer's MapUnderlay (yaml and image bytes).

#include "document/mapunderlay.h"

namespace musb::store {

using doc::MapUnderlay;
using doc::readMapUnderlay;

} // namespace musb::store
