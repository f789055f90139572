// The structured-light stages of ApplyKinectNoise (renderers/sensors/kinect_model.h) for the lanes
// engine, KinectNoiseParams::Generator::kXoshiro128Lanes: the same model, stages and dropout rules
// as the reference and fast stages, in float and in passes the compiler vectorises (SSE2, the
// x86-64 baseline; no -march) and for AVX2 and AVX-512, one of which runs where the CPU has it (the
// same bits: no fused multiply-add, see renderers/sensors/CMakeLists.txt), with other draws:
//  - normal draws: LaneNormals, 8 xoshiro128++ lanes (Blackman & Vigna, ACM TOMS 2021) and the
//    Box-Muller transform with polynomial log / sin / cos (relative error ~1e-7, float); two
//    32-bit outputs give two draws. The lateral stream draws 2 W a row, the axial stream W a row
//    (one a pixel, used where the pixel has a return), so each draw belongs to a pixel.
//  - incidence: depth-gradient tangents (or the rendered normals) branch-free over padded rows,
//    the cutoff on the cosine, theta from the polynomial acos of kinect_model_fast.h;
//  - projector shadow: kinect_fast's per-row z-buffer of inverse depth, in float, its per-pixel passes
//    branch-free, the fill with a segment's first three cells unrolled;
//  - lateral resampling: a per-cell flag (the four corners valid and on one surface) computed in one
//    vectorised pass, so a jittered sample is a nearest lookup plus, where the flag is set, bilinear;
//  - axial noise and quantisation in one vectorised pass per row, then mask and normals.
// The buffers are per thread and kept from frame to frame (no allocation per frame but the output).
// Depths differ from the other engines' by the draws; the model's statistics are the same (the
// kinect_model tests run for all three engines). Deterministic for a seed (integer draws, float
// arithmetic without contraction).
#pragma once

#include <cstddef>
#include <cstdint>

#include "renderers/renderer.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench::kinect_simd {

/// The instruction sets the lanes code is compiled for: the x86-64 baseline (SSE2), AVX2 and AVX-512
/// (F, BW, DQ, VL). All give the same bits (kinect_model_simd_test runs each the CPU has).
enum class Isa { kBaseline, kAvx2, kAvx512 };
/// The widest of them this CPU has.
Isa BestIsa();

/// N(0, 1) draws from 8 xoshiro128++ lanes and the Box-Muller transform, 16 at a time.
class LaneNormals {
 public:
  static constexpr int kLanes = 8;
  static constexpr int kBlock = 2 * kLanes;  // draws per step
  /// Lane states from splitmix64 over `seed`.
  explicit LaneNormals(uint64_t seed);
  /// Writes n draws to out; out must hold RoundUp(n) floats (whole blocks are drawn).
  void Fill(float* out, size_t n, Isa isa = BestIsa());
  static size_t RoundUp(size_t n) { return (n + kBlock - 1) / kBlock * kBlock; }

 private:
  uint32_t s_[4][kLanes];  // xoshiro128++'s four state words, per lane
};

/// Writes the noisy depth, mask (when clean has one) and normals (when clean has them) into *out,
/// whose depth, mask and normals have clean's sizes. params valid, mode kNguyen2012.
void StructuredLightStages(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                           RenderedView* out, Isa isa = BestIsa());

}  // namespace perceptbench::kinect_simd
