// Compact binary form of a RenderedView for the content cache: a fixed header, then the raw image
// arrays. Little-endian hosts only (the cache is local to a machine).
//
// Layout (version 1): "PBRV" u32 version | i32 width, height | f64 fx, fy, cx, cy |
//   f64[16] T_world_cam (column-major 4x4) | 4 images (depth f32, rgb u8, mask u16, normals f32),
//   each: i32 width, height, channels | raw data (width * height * channels elements).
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
