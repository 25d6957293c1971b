// A model header that includes only its own layer and the standard library: no fault.
#include "model/types.h"

#include <vector>
