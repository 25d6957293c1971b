#pragma once
// The undo command ChangeRegion.

#include "featureedit.h"

namespace musb::doc {

/// Changes one region's properties or geometry (name, class, vertices typed in, a vertex inserted or removed).
class ChangeRegion final : public FeatureEdit
{
public:
    using FeatureEdit::FeatureEdit;
    int id() const override { return 4; }
};

} // namespace musb::doc
