// Binary PLY -> ASCII PLY rewriting, for the one binary layout assimp 5.2 misreads (internal to mesh_io).
//
// assimp 5.2's PLY parser drops a 0x0a byte that directly follows `end_header\n` in a binary file, so every
// value after it is read one byte off (a box of 80 mm whose first vertex x is -0.04 f = 0a d7 23 bd fails
// validation with out-of-range face indices). Other first bytes (0x00, 0x09, 0x0d, 0x20, ...) are read
// correctly. The loader hands such a file to assimp as the equivalent ASCII PLY instead: same header (format
// line changed), every value printed so that it parses back to the same binary value (floats with 9 and
// doubles with 17 significant digits, integers exactly).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench::mesh_io_internal {

/// True when `bytes` is a binary PLY whose body starts with the byte assimp drops.
bool AssimpMisreadsBinaryPly(std::string_view bytes);

/// The ASCII PLY holding the same header and values as the binary PLY `bytes`. Errors: InvalidInput for a
/// header that is not a binary PLY, an unknown property type, or a body shorter than its header declares.
Result<std::string> BinaryPlyToAscii(std::string_view bytes);

}  // namespace perceptbench::mesh_io_internal
