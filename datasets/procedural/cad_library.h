// Procedural CAD library: parameterised, watertight, coloured triangle meshes of household (indoor) and street
// (outdoor) object classes at real-world sizes, in many seeded variants per class. It stands in for the CAD
// model sets the 2011 papers downloaded (p01's household objects with 0-order affordances, p03's 43 street
// models of car/pedestrian/tree/building/trunk/pole/traffic sign, p04's ten textureless tools).
//
// Model frame (every model): metres; origin at the centre of the axis-aligned bounding box; +z up in the
// model's upright (canonical) pose; objects with a front (car, pedestrian, mug handle, traffic sign face) face
// +x. Resting on a support plane upright means the plane is z = Bounds().min().z().
//
// Each model carries:
//   - per-vertex colours (linear RGB in [0, 1]); the die also has a generated texture (uvs follow the OpenGL
//     / OBJ convention: (0, 0) is the bottom-left corner of the image, image row = (1 - v) * height),
//   - the centre of mass computed from the closed mesh volume (mesh_ops.h ComputeMassProperties; for models
//     made of appended, interpenetrating parts the overlap counts twice, flagged by metadata
//     "interpenetrating_parts" = "true"),
//   - BOP-style symmetries where they are obvious from the geometry and colouring (models_info.json
//     semantics: continuous about an axis through `offset`, discrete as a 4x4 transform T with model = T*model;
//     the identity is never listed),
//   - metadata (all values are strings):
//       "environment"                "indoor" | "outdoor"
//       "affordances"                comma-separated, sorted, from: containment, graspable, liquid_containment,
//                                    pourable, rollable, stackable_onto, support, unstable (p01 Sec. II's
//                                    0-order affordances plus graspable/pourable/support)
//       "pose_dependent_affordances" the subset hidden in some stable resting poses (p01's "hidden" 0-order
//                                    affordances: a mug contains only upright, a cylinder rolls only lying)
//       "description", "dimensions_m" ("x y z" bounding-box sides), "volume_m3", "interpenetrating_parts",
//       "generator" ("perceptbench_procedural_v1"), "variant", "seed", and "texture" when textured.
//
// Determinism: a model is a pure function of (category, variant, seed): its draws come from
// Rng(StreamSeed(seed, model id, "procedural_cad")). Variant 0 is the nominal model of the class (nominal
// parameters, independent of the seed); variants >= 1 vary size, proportions and colour within realistic ranges.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench::procedural {

/// Which category list CadCategories returns.
/// kTools: the ten textureless tools of paper p04 (environment "indoor", but not in the kIndoor list, which
/// holds the household classes that worlds and p01's tabletops draw from).
enum class CadEnvironment { kAll, kIndoor, kOutdoor, kTools };

/// Category names (stable snake_case): indoor ones first, then outdoor ones, then the tools, each in a fixed order.
/// Indoor: cylinder can ball box book open_box mug cup bowl plate bottle cone torus die plane_patch.
/// Outdoor: car pedestrian tree building trunk pole traffic_sign.
/// Tools (paper p04, Fig. 5; cad_tools.cpp): parts_box plier wood driver wrench stapler e_driver charger hammer
/// block.
std::vector<std::string> CadCategories(CadEnvironment environment = CadEnvironment::kAll);

/// What MakeCadLibrary builds.
struct CadLibrarySpec {
  std::vector<std::string> categories;  // category names; empty = all of CadCategories()
  int instances_per_category = 1;       // variants 0 .. n-1 of each category, 1 <= n <= 1000
  uint64_t seed = 0;                    // experiment seed; with the model id it seeds every draw
  /// Names the bad field: an unknown or duplicated category (listing the valid names), or a count out of range.
  Status Validate() const;
};

/// Builds instances_per_category variants of every listed category, in spec order (category-major).
/// Model ids are "<category>_<variant>" with the variant zero-padded to two digits ("mug_03", "mug_120").
Result<std::vector<CadModel>> MakeCadLibrary(const CadLibrarySpec& spec);

/// One model. InvalidInput for an unknown category (the message lists the valid names) or variant < 0.
Result<CadModel> MakeCadModel(const std::string& category, int variant, uint64_t seed);

/// The model id MakeCadModel gives (category + "_" + zero-padded variant).
std::string CadModelId(const std::string& category, int variant);

}  // namespace perceptbench::procedural
