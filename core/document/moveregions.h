#pragma once
// The undo command MoveRegions.

#include "featureedit.h"

namespace musb::doc {

/// Moves whole regions and the doorways between them.
class MoveRegions final : public FeatureEdit
{
public:
    using FeatureEdit::FeatureEdit;
    int id() const override { return 2; }
};

} // namespace musb::doc
