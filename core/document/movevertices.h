#pragma once
// The undo command MoveVertices.

#include "featureedit.h"

namespace musb::doc {

/// Moves vertices of regions (shared vertices of neighbours included) and the doorway ends on them.
class MoveVertices final : public FeatureEdit
{
public:
    using FeatureEdit::FeatureEdit;
    int id() const override { return 1; }
};

} // namespace musb::doc
