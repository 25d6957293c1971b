// A document source that includes a Widgets class: the layer check must refuse it.
#include "planning/planner.h"

#include <QWidget>
