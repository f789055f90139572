// Compact binary form of a RenderedView for the content cache: a fixed header, then the image arrays,
// losslessly compressed, so a cached view decodes to the bit-identical view the renderer returned
// (depth, normals and every other array). Little-endian hosts only (the cache is local to a machine).
//
// Layout: "PBRV" u32 version | i32 width, height | f64 fx, fy, cx, cy | f64[16] T_world_cam
//   (column-major 4x4) | 4 images (depth f32, rgb u8, mask u16, normals f32), each:
//   version 1 (read only): i32 width, height, channels | raw data (width * height * channels elements);
//   version 2 (written):   i32 width, height, channels | u64 n | n bytes: zstd frame (with content
//     size and checksum) of the raw data
//     byte-planed (all first bytes of the elements, then all second bytes, ...), which puts the
//     slowly varying high bytes of neighbouring floats next to each other.
// Lossless rather than 16-bit millimetre depth: a millimetre grid moves depth by up to 0.5 mm and the
// rendered depth is not on that grid, so results computed from a cached view would differ from those
// computed from a fresh render (and between a cold and a warm cache).
#pragma once

#include <string>
#include <string_view>

#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"

namespace perceptbench {

std::string SerializeRenderedView(const RenderedView& view);
/// Inverse of SerializeRenderedView; InvalidInput on a bad magic, version, size or trailing bytes.
Result<RenderedView> DeserializeRenderedView(std::string_view bytes);

}  // namespace perceptbench
