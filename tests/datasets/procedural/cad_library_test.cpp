#include "datasets/procedural/cad_library.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/procedural/mesh_ops.h"
#include "tests/datasets/procedural/mesh_checks.h"

namespace perceptbench::procedural {
namespace {

using test_util::IsWatertight;
using test_util::SignedVolume;

constexpr uint64_t kSeed = 20110509;
constexpr int kVariants = 4;  // variants 0..3 of every category

// Largest bounding-box side (metres) every variant of a category must fall in: real-world sizes.
const std::map<std::string, std::pair<double, double>>& SizeRange() {
  static const std::map<std::string, std::pair<double, double>> r = {
      {"cylinder", {0.04, 0.26}},   {"can", {0.06, 0.17}},      {"ball", {0.05, 0.25}},
      {"box", {0.05, 0.36}},        {"book", {0.16, 0.31}},     {"open_box", {0.1, 0.51}},
      {"mug", {0.07, 0.17}},        {"cup", {0.06, 0.13}},      {"bowl", {0.11, 0.21}},
      {"plate", {0.17, 0.29}},      {"bottle", {0.17, 0.33}},   {"cone", {0.05, 0.31}},
      {"torus", {0.06, 0.29}},      {"die", {0.011, 0.031}},    {"plane_patch", {0.2, 1.21}},
      {"car", {3.5, 5.1}},          {"pedestrian", {1.5, 2.0}}, {"tree", {3.0, 16.0}},
      {"building", {6.0, 31.0}},    {"trunk", {1.4, 4.1}},      {"pole", {2.9, 10.3}},
      {"traffic_sign", {2.0, 3.5}},
      // Paper p04's tools (sizes of cad_tools.cpp, scaled by 0.85-1.15).
      {"parts_box", {0.10, 0.14}},  {"plier", {0.15, 0.21}},    {"wood", {0.25, 0.35}},
      {"driver", {0.17, 0.23}},     {"wrench", {0.14, 0.20}},   {"stapler", {0.13, 0.19}},
      {"e_driver", {0.15, 0.21}},   {"charger", {0.11, 0.17}},  {"hammer", {0.27, 0.37}},
      {"block", {0.05, 0.07}},
  };
  return r;
}

std::vector<double> Dimensions(const CadModel& m) {
  std::istringstream in(m.metadata.at("dimensions_m"));
  std::vector<double> d(3);
  in >> d[0] >> d[1] >> d[2];
  return d;
}

TEST(CadLibraryTest, CategoryListsAreFixedAndSnakeCase) {
  const auto all = CadCategories();
  const auto indoor = CadCategories(CadEnvironment::kIndoor);
  const auto outdoor = CadCategories(CadEnvironment::kOutdoor);
  EXPECT_EQ(indoor.size(), 15u);
  EXPECT_EQ(outdoor.size(), 7u);
  const auto tools = CadCategories(CadEnvironment::kTools);
  EXPECT_EQ(tools, (std::vector<std::string>{"parts_box", "plier", "wood", "driver", "wrench", "stapler", "e_driver",
                                             "charger", "hammer", "block"}));
  ASSERT_EQ(all.size(), indoor.size() + outdoor.size() + tools.size());
  EXPECT_EQ(all.front(), "cylinder");
  EXPECT_EQ(outdoor.front(), "car");
  EXPECT_EQ(outdoor.back(), "traffic_sign");
  EXPECT_EQ(all.back(), "block");
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  for (const auto& c : all) {
    EXPECT_EQ(c.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos) << c;
    EXPECT_TRUE(SizeRange().count(c)) << c;
  }
}

TEST(CadLibraryTest, EveryCategoryAndVariantIsValidWatertightAndRealSized) {
  const std::set<std::string> vocabulary = {"containment", "graspable", "liquid_containment", "pourable",
                                            "rollable",    "stackable_onto", "support",     "unstable"};
  for (const auto& category : CadCategories()) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE(category + " variant " + std::to_string(v));
      auto r = MakeCadModel(category, v, kSeed);
      ASSERT_TRUE(r.ok()) << r.status().message();
      const CadModel& m = *r;
      EXPECT_EQ(m.id, CadModelId(category, v));
      EXPECT_EQ(m.category, category);
      ASSERT_TRUE(m.mesh);
      const Mesh& mesh = *m.mesh;
      ASSERT_TRUE(mesh.Validate().ok()) << mesh.Validate().message();
      EXPECT_TRUE(IsWatertight(mesh));
      EXPECT_LT(mesh.triangles.size(), 40000u);
      ASSERT_EQ(mesh.colors.size(), mesh.vertices.size());
      ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
      for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        EXPECT_TRUE((mesh.colors[i].array() >= 0).all() && (mesh.colors[i].array() <= 1).all());
        EXPECT_NEAR(mesh.normals[i].norm(), 1.0, 1e-4);
      }
      const double volume = SignedVolume(mesh);
      EXPECT_GT(volume, 0);
      EXPECT_NEAR(std::stod(m.metadata.at("volume_m3")) / volume, 1.0, 1e-5);
      // Model frame: bounding box centred at the origin.
      const Eigen::AlignedBox3f box = mesh.Bounds();
      EXPECT_LT(box.center().norm(), 1e-4 * box.diagonal().norm());
      EXPECT_TRUE(box.contains(m.center_of_mass));
      const auto dims = Dimensions(m);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(dims[k], box.sizes()[k], 1e-4 * box.sizes().maxCoeff());
      const double largest = *std::max_element(dims.begin(), dims.end());
      EXPECT_GE(largest, SizeRange().at(category).first);
      EXPECT_LE(largest, SizeRange().at(category).second);
      // Metadata.
      for (const char* key : {"environment", "affordances", "pose_dependent_affordances", "description",
                              "interpenetrating_parts", "generator", "variant", "seed"}) {
        EXPECT_TRUE(m.metadata.count(key)) << key;
      }
      const auto indoor_names = CadCategories(CadEnvironment::kIndoor);
      const auto tool_names = CadCategories(CadEnvironment::kTools);
      const bool listed_indoor = std::count(indoor_names.begin(), indoor_names.end(), category) == 1 ||
                                 std::count(tool_names.begin(), tool_names.end(), category) == 1;
      EXPECT_EQ(m.metadata.at("environment"), listed_indoor ? "indoor" : "outdoor");
      std::set<std::string> afford;
      for (const char* key : {"affordances", "pose_dependent_affordances"}) {
        std::stringstream ss(m.metadata.at(key));
        for (std::string a; std::getline(ss, a, ',');) {
          EXPECT_TRUE(vocabulary.count(a)) << a;
          if (std::string(key) == "affordances") afford.insert(a);
          if (std::string(key) != "affordances") {
            EXPECT_TRUE(afford.count(a)) << a << " is pose dependent but not afforded";
          }
        }
      }
      // Where the parts are not interpenetrating, the library's COM is the closed-volume COM.
      const MassProperties mp = ComputeMassProperties(mesh);
      EXPECT_LT((mp.center_of_mass.cast<float>() - m.center_of_mass).norm(), 1e-5);
    }
  }
}

TEST(CadLibraryTest, SymmetriesMapTheModelOntoItself) {
  for (const auto& category : CadCategories()) {
    for (int v = 0; v < 2; ++v) {
      SCOPED_TRACE(category + " variant " + std::to_string(v));
      const CadModel m = MakeCadModel(category, v, kSeed).value();
      const Mesh& mesh = *m.mesh;
      for (const auto& s : m.symmetries) {
        if (s.kind == Symmetry::Kind::kContinuous) {
          // The centre of mass lies on the axis; rotating by a small angle keeps every vertex's distance to the
          // axis and its height along it.
          const Eigen::Vector3d c = m.center_of_mass.cast<double>() - s.offset;
          EXPECT_LT((c - c.dot(s.axis) * s.axis).norm(), 1e-5);
          continue;
        }
        // Discrete: every transformed vertex coincides with a vertex of the model (1e-5 of the diagonal).
        const double tol = 1e-5 * mesh.Bounds().diagonal().norm();
        const Eigen::Affine3d t(s.transform);
        ASSERT_LT((t.linear() * t.linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
        EXPECT_NEAR(t.linear().determinant(), 1.0, 1e-9);
        for (const auto& p : mesh.vertices) {
          const Eigen::Vector3d q = t * p.cast<double>();
          double best = 1e9;
          for (const auto& o : mesh.vertices) best = std::min(best, (o.cast<double>() - q).norm());
          ASSERT_LT(best, tol) << "vertex " << p.transpose() << " maps off the model";
        }
      }
    }
  }
}

TEST(CadLibraryTest, VariantsAreDeterministicAndDiffer) {
  for (const auto& category : CadCategories()) {
    SCOPED_TRACE(category);
    const CadModel a = MakeCadModel(category, 2, kSeed).value();
    const CadModel b = MakeCadModel(category, 2, kSeed).value();
    EXPECT_EQ(a.mesh->vertices, b.mesh->vertices);
    EXPECT_EQ(a.mesh->colors, b.mesh->colors);
    EXPECT_EQ(a.metadata, b.metadata);
    const CadModel other_variant = MakeCadModel(category, 3, kSeed).value();
    const CadModel other_seed = MakeCadModel(category, 2, kSeed + 1).value();
    EXPECT_NE(a.metadata.at("dimensions_m"), other_variant.metadata.at("dimensions_m"));
    EXPECT_NE(a.metadata.at("dimensions_m"), other_seed.metadata.at("dimensions_m"));
    // Variant 0 is the nominal model for every seed.
    EXPECT_EQ(MakeCadModel(category, 0, 1).value().mesh->vertices, MakeCadModel(category, 0, 2).value().mesh->vertices);
  }
}

TEST(CadLibraryTest, PaperP04ToolsAreClosedTexturelessAndLieFlat) {
  for (const auto& category : CadCategories(CadEnvironment::kTools)) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE(category + " variant " + std::to_string(v));
      const CadModel m = MakeCadModel(category, v, kSeed).value();
      const Mesh& mesh = *m.mesh;
      EXPECT_TRUE(IsWatertight(mesh));
      EXPECT_TRUE(m.mesh->texture == nullptr);
      // One albedo: every vertex has the first vertex's colour.
      for (const auto& c : mesh.colors) ASSERT_TRUE(c.isApprox(mesh.colors.front(), 1e-6f));
      // Hand-held sizes: longest side 5-37 cm, and the shortest at least 5 mm (no degenerate sheet).
      const auto dims = Dimensions(m);
      EXPECT_GE(*std::min_element(dims.begin(), dims.end()), 0.005);
      EXPECT_LE(*std::max_element(dims.begin(), dims.end()), 0.37);
      EXPECT_EQ(m.metadata.at("environment"), "indoor");
    }
  }
  // The rectangular ones are cuboids: the volume is the bounding box's.
  for (const char* category : {"parts_box", "wood", "block"}) {
    const CadModel m = MakeCadModel(category, 1, kSeed).value();
    const auto d = Dimensions(m);
    EXPECT_NEAR(SignedVolume(*m.mesh) / (d[0] * d[1] * d[2]), 1.0, 1e-4) << category;  // metadata: 5 digits
  }
  // The tools are not household classes: the indoor list (worlds, p01 tabletops) does not grow.
  const auto indoor = CadCategories(CadEnvironment::kIndoor);
  EXPECT_EQ(std::count(indoor.begin(), indoor.end(), "plier"), 0);
}

TEST(CadLibraryTest, KnownShapesHaveAnalyticVolumesAndCentres) {
  const CadModel cyl = MakeCadModel("cylinder", 1, kSeed).value();
  auto d = Dimensions(cyl);
  const double polygon = 0.5 * 48 * std::sin(2 * M_PI / 48) / M_PI;  // 48-gon area / circle area
  EXPECT_NEAR(SignedVolume(*cyl.mesh) / (M_PI * d[0] * d[0] / 4 * d[2] * polygon), 1.0, 1e-4);
  EXPECT_LT(cyl.center_of_mass.norm(), 1e-5);

  const CadModel box = MakeCadModel("open_box", 2, kSeed).value();
  d = Dimensions(box);
  const double t = std::stod(box.metadata.at("wall_thickness_m"));
  EXPECT_NEAR(SignedVolume(*box.mesh), d[0] * d[1] * d[2] - (d[0] - 2 * t) * (d[1] - 2 * t) * (d[2] - t), 1e-7);
  EXPECT_LT(box.center_of_mass.z(), 0);  // open top: mass sits low

  const CadModel die = MakeCadModel("die", 0, kSeed).value();
  d = Dimensions(die);
  EXPECT_NEAR(SignedVolume(*die.mesh), d[0] * d[1] * d[2], 1e-10);
  EXPECT_NEAR(d[0], 0.016, 1e-6);

  const CadModel mug = MakeCadModel("mug", 0, kSeed).value();
  // The handle pulls the centre of mass off the body's axis towards +x (nominal top radius 41 mm; the
  // body's -x side is the bounding box's -x side).
  EXPECT_GT(mug.center_of_mass.x(), mug.mesh->Bounds().min().x() + 0.041 + 0.001);
  EXPECT_EQ(mug.metadata.at("interpenetrating_parts"), "true");
  EXPECT_EQ(mug.metadata.at("pose_dependent_affordances"), "containment,liquid_containment,pourable");
  EXPECT_TRUE(mug.symmetries.empty());
  const CadModel cup = MakeCadModel("cup", 0, kSeed).value();
  ASSERT_EQ(cup.symmetries.size(), 1u);
  EXPECT_EQ(cup.symmetries[0].kind, Symmetry::Kind::kContinuous);
}

TEST(CadLibraryTest, DieTextureShowsThePips) {
  const CadModel die = MakeCadModel("die", 0, kSeed).value();
  const Mesh& m = *die.mesh;
  ASSERT_TRUE(m.texture);
  ASSERT_EQ(m.uvs.size(), m.vertices.size());
  // Centre of a face in uv: mean of the uvs of the triangles whose normal is +z (face 1: one central pip) or
  // -z (face 6: no central pip).
  auto face_centre_texel = [&](float nz) {
    Eigen::Vector2f uv = Eigen::Vector2f::Zero();
    int n = 0;
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      if (std::abs(m.normals[i].z() - nz) < 1e-4) {
        uv += m.uvs[i];
        ++n;
      }
    }
    uv /= static_cast<float>(n);
    const int col = static_cast<int>(uv.x() * m.texture->width);
    const int row = static_cast<int>((1 - uv.y()) * m.texture->height);  // v = 0 is the bottom row
    return m.texture->at(col, row, 0);
  };
  EXPECT_LT(face_centre_texel(1.0f), 60);   // black pip at the centre of the "1"
  EXPECT_GT(face_centre_texel(-1.0f), 200); // white body at the centre of the "6"
}

TEST(CadLibraryTest, LibrarySpecIsValidatedAndOrdered) {
  CadLibrarySpec spec;
  spec.categories = {"mug", "car"};
  spec.instances_per_category = 3;
  spec.seed = 5;
  auto lib = MakeCadLibrary(spec);
  ASSERT_TRUE(lib.ok()) << lib.status().message();
  ASSERT_EQ(lib->size(), 6u);
  EXPECT_EQ((*lib)[0].id, "mug_00");
  EXPECT_EQ((*lib)[2].id, "mug_02");
  EXPECT_EQ((*lib)[3].id, "car_00");
  EXPECT_EQ(CadModelId("mug", 120), "mug_120");

  spec.categories = {"mug", "teapot"};
  auto bad = MakeCadLibrary(spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(bad.status().message().find("teapot"), std::string::npos);
  EXPECT_NE(bad.status().message().find("traffic_sign"), std::string::npos) << "lists the valid names";
  spec.categories = {"mug", "mug"};
  EXPECT_FALSE(spec.Validate().ok());
  spec.categories = {};
  spec.instances_per_category = 0;
  EXPECT_NE(spec.Validate().message().find("instances_per_category"), std::string::npos);
  auto unknown = MakeCadModel("Mug", 0, 1);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("cylinder"), std::string::npos);
  EXPECT_FALSE(MakeCadModel("mug", -1, 1).ok());

  spec.instances_per_category = 1;
  auto all = MakeCadLibrary(spec);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), CadCategories().size());
}

}  // namespace
}  // namespace perceptbench::procedural
