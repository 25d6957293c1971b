#pragma once
// The undo command ChangeDoorway.

#include "featureedit.h"

namespace musb::doc {

/// Changes one doorway
class ChangeDoorway final : public FeatureEdit
{
public:
    using FeatureEdit::FeatureEdit;
    int id() const override { return 3; }
};

} // namespace musb::doc
