// The structured-light stages of ApplyKinectNoise (renderers/sensors/kinect_model.h) for the fast
// engine, KinectNoiseParams::Generator::kXoshiroZiggurat: the same model, stages, draws (the same
// xoshiro256++ / ziggurat streams in the same order) and dropout rules, with arithmetic that does
// not keep the reference stages' bits:
//  - incidence: cos(theta) = |n . r| / sqrt(|n|^2 |r|^2) with r the pixel's ray (no normalisation of
//    both vectors), the incidence cutoff compared on the cosine, theta = AcosPolynomial (max error
//    2.2e-8 rad) where the noise needs it;
//  - projector shadow: the per-row z-buffer holds inverse depth (linear along a planar segment),
//    one division per pixel and one per segment instead of four per z-buffer cell; shadowed if
//    z * (1 / z_buffer) > 1 + shadow_depth_tolerance;
//  - lateral and axial noise, quantisation, mask and normals in one pass over the pixels.
// Depths differ from the reference stages' by rounding (and, at the dropout and quantisation
// thresholds, by a whole step or a dropped return); the model's statistics are the same (the
// kinect_model tests run for both engines).
#pragma once

#include <cstdint>

#include "renderers/renderer.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench::kinect_fast {

/// acos(c) for c in [0, 1]: Abramowitz & Stegun 4.4.46, sqrt(1 - c) times a degree-7 polynomial,
/// |error| <= 2.2e-8 rad (at c = 0, the truncated constant term; A & S state 2e-8).
double AcosPolynomial(double c);

/// Writes the noisy depth, mask (when clean has one) and normals (when clean has them) into *out,
/// whose depth, mask and normals have clean's sizes. params valid, mode kNguyen2012.
void StructuredLightStages(const RenderedView& clean, const KinectNoiseParams& params, uint64_t seed,
                           RenderedView* out);

}  // namespace perceptbench::kinect_fast
