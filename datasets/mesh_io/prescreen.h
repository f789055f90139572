// Byte-level sanity checks of mesh files before assimp parses them (internal to mesh_io; see mesh_loader.h).
// Each check rejects what drives assimp's importers out of memory or out of bounds: declared element counts
// that cannot fit in the file, indices beyond the declared data, chunk tables that point past the end.
// They are necessary, not sufficient: a file that passes may still be rejected by assimp or the loader.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "datasets/core/status.h"

namespace perceptbench::mesh_io_internal {

/// Dispatches on the lower-case extension (obj, ply, stl, off, gltf, glb). `dir` is the file's folder, used to
/// check the sizes of external glTF buffers. Messages do not include the path (the caller adds it).
Status PrescreenMeshBytes(std::string_view bytes, const std::string& ext, const std::string& dir,
                          int64_t max_buffer_bytes);

Status PrescreenPly(std::string_view bytes);
Status PrescreenOff(std::string_view bytes);
Status PrescreenStl(std::string_view bytes);
Status PrescreenObj(std::string_view bytes);
/// `bin_chunk_bytes` < 0: no embedded binary chunk (a .gltf file).
Status PrescreenGltfJson(std::string_view json, int64_t bin_chunk_bytes, const std::string& dir, int64_t max_buffer_bytes);
Status PrescreenGlb(std::string_view bytes, const std::string& dir, int64_t max_buffer_bytes);

}  // namespace perceptbench::mesh_io_internal
