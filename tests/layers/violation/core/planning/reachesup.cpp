// A planner source that reaches a higher layer and Qt: the layer check must refuse both lines.
#include "document/homefile.h"
#include "model/home.h"

#include <QString>
