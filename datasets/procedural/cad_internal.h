// Internal to the procedural CAD library (cad_library.cpp, cad_tools.cpp): the seeded draws every category
// generator takes, what a generator returns, and the shared construction helpers. Not for other modules.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/mesh.h"

namespace perceptbench::procedural::cad_internal {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;

// ---------------------------------------------------------------------------------------------------------
// Random draws. Variant 0 returns the nominal value of every parameter without drawing; other variants draw
// uniformly in [lo, hi] from the model's own stream (bit-exact: no std distributions). Shape details that are
// always random (canopy lumps, bark) use Uniform01(); for variant 0 that stream ignores the seed, so the
// nominal model is the same for every seed.
class Draw {
 public:
  Draw(uint64_t seed, const std::string& model_id, bool nominal)
      : rng_(StreamSeed(nominal ? 0 : seed, model_id, "procedural_cad")), nominal_(nominal) {}

  double Uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double U(double nominal, double lo, double hi) { return nominal_ ? nominal : lo + (hi - lo) * Uniform01(); }
  int Int(int nominal, int lo, int hi) {  // inclusive range
    if (nominal_) return nominal;
    return lo + static_cast<int>(std::min<double>(hi - lo, std::floor(Uniform01() * (hi - lo + 1))));
  }
  bool Chance(double p) { return !nominal_ && Uniform01() < p; }
  template <typename T>
  const T& Pick(const std::vector<T>& options) {  // nominal: the first option
    return options[Int(0, 0, static_cast<int>(options.size()) - 1)];
  }
  // A palette colour, jittered a little in brightness and hue for random variants.
  Vector3f Color(const std::vector<Vector3f>& palette) {
    Vector3f c = Pick(palette);
    if (nominal_) return c;
    const float gain = static_cast<float>(U(1.0, 0.88, 1.12));
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(c[k] * gain * static_cast<float>(U(1.0, 0.96, 1.04)), 0.0f, 1.0f);
    return c;
  }
  bool nominal() const { return nominal_; }

 private:
  Rng rng_;
  bool nominal_;
};

// What a category generator returns, in its own construction frame (later centred on the bounding box).
struct Built {
  Mesh mesh;
  std::vector<Symmetry> symmetries;  // in the construction frame
  std::vector<std::string> affordances;
  std::vector<std::string> pose_dependent;
  std::string description;
  bool interpenetrating = false;
  std::map<std::string, std::string> extra;  // category-specific metadata
};

using Generator = std::function<Built(Draw&)>;

/// sRGB 8-bit to linear RGB in [0, 1] (IEC 61966-2-1 transfer function).
Vector3f Srgb(int r, int g, int b);
/// Rotation by `angle` (radians) about `axis` through `centre`, as a 4x4 transform.
Eigen::Matrix4d RotationAbout(const Vector3d& axis, double angle, const Vector3d& centre);
/// A discrete BOP symmetry T (model = T * model).
Symmetry Discrete(const Eigen::Matrix4d& t);
/// Proper rotations mapping an axis-aligned box (sides sx, sy, sz, centred at `c`) onto itself, identity excluded.
std::vector<Symmetry> BoxSymmetries(double sx, double sy, double sz, const Vector3d& c);
/// Rotation taking the builders' (u, v, w) frame to the world: u -> x, v -> z, w -> -y (a polygon drawn in the
/// (x, z) plane extruded along y).
Eigen::Affine3d UvwToXzy();
Mesh Transformed(Mesh m, const Eigen::Affine3d& t);
Mesh Translated(Mesh m, const Vector3d& t);
Mesh Colored(Mesh m, const Vector3f& c);

/// A category of the tool set of paper p04 (cad_tools.cpp).
struct ToolCategory {
  const char* name;
  Generator make;
};
/// The ten textureless tools of paper p04 (Fig. 5), in the paper's order.
const std::vector<ToolCategory>& ToolCategories();

}  // namespace perceptbench::procedural::cad_internal
