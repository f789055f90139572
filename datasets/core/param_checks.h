// The Validate() helpers live in the bottom layer (datasets/core/param_checks.h) so datasets/ and
// renderers/ params can use them too; this header keeps the methods' include path.
#pragma once

#include "datasets/core/param_checks.h"
