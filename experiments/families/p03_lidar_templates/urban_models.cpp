// The urban models of paper p03's stand-in data (lidar_segments.h): the procedural CAD library's
// models, and building facade sections.
#include <algorithm>
#include <memory>
#include <random>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"
#include "experiments/families/p03_lidar_templates/lidar_segments.h"

namespace perceptbench::p03 {
namespace {

double U(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Facade section: a wall slab facing +x with window frames, sills, pilasters and an optional cornice.
// Model frame: ground at z = 0 before centring (CenterOnBounds centres it like the CAD library).
Mesh MakeFacade(Rng& rng) {
  const double width = U(rng, 4.0, 12.0), height = U(rng, 3.0, 9.0), thick = U(rng, 0.25, 0.5);
  auto box = [](double sx, double sy, double sz, const Eigen::Vector3d& c) {
    Mesh b = procedural::MakeBox(sx, sy, sz);
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translation() = c;
    procedural::TransformMesh(b, t);
    return b;
  };
  Mesh m = box(thick, width, height, {0, 0, height / 2});
  const double front = thick / 2;
  const double bay = U(rng, 1.6, 2.6), storey = U(rng, 2.8, 3.4);
  const int cols = std::max(1, static_cast<int>(width / bay)), rows = std::max(1, static_cast<int>(height / storey));
  const double win_w = U(rng, 0.7, 1.2), win_h = U(rng, 1.0, 1.6), frame = 0.08, depth = U(rng, 0.05, 0.15);
  for (int r = 0; r < rows; ++r) {
    const double zc = (r + 0.55) * height / rows;
    for (int c = 0; c < cols; ++c) {
      const double yc = -width / 2 + (c + 0.5) * width / cols;
      // Frame: two jambs, a head and a protruding sill.
      m.Append(box(depth, frame, win_h, {front + depth / 2, yc - win_w / 2, zc}));
      m.Append(box(depth, frame, win_h, {front + depth / 2, yc + win_w / 2, zc}));
      m.Append(box(depth, win_w + frame, frame, {front + depth / 2, yc, zc + win_h / 2}));
      m.Append(box(2.5 * depth, win_w + 0.2, 0.08, {front + 1.25 * depth, yc, zc - win_h / 2}));
    }
  }
  if (std::bernoulli_distribution(0.5)(rng)) {  // pilasters between the bays
    for (int c = 0; c <= cols; ++c) {
      m.Append(box(0.15, 0.35, height, {front + 0.075, -width / 2 + c * width / cols, height / 2}));
    }
  }
  if (std::bernoulli_distribution(0.5)(rng)) m.Append(box(0.35, width, 0.3, {front + 0.175, 0, height - 0.15}));
  m.colors.assign(m.vertices.size(), Eigen::Vector3f(0.75f, 0.7f, 0.62f));
  return m;
}

}  // namespace

Result<CadModel> MakeUrbanModel(const std::string& label, int variant, uint64_t seed) {
  if (label != "building") return procedural::MakeCadModel(label, variant, seed);
  if (variant < 0) return InvalidInput("MakeUrbanModel: variant must be >= 0");
  CadModel m;
  m.id = procedural::CadModelId("facade", variant);
  m.category = "building";
  Rng rng(StreamSeed(seed, m.id, "p03_facade"));
  auto mesh = std::make_shared<Mesh>(MakeFacade(rng));
  procedural::CenterOnBounds(*mesh);
  PB_RETURN_IF_ERROR(mesh->Validate().WithContext("facade " + m.id));
  m.mesh = mesh;
  m.metadata["environment"] = "outdoor";
  m.metadata["description"] = "building facade section with window frames";
  return m;
}

}  // namespace perceptbench::p03
