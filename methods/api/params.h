// The params JSON codec lives in the bottom layer (datasets/core/params.h) so datasets/ and
// renderers/ params can use it too; this header keeps the methods' include path.
#pragma once

#include "datasets/core/params.h"
