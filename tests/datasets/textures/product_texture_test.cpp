#include "datasets/textures/product_texture.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <map>

#include "datasets/procedural/cad_library.h"

namespace perceptbench::textures {
namespace {

constexpr uint64_t kTextureSeed = 20110509;

// The map from a triangle (in its own plane, metres) to texels: singular values = texels per metre
// along the two principal directions; `orientation` > 0 when it keeps the triangle's winding (the
// artwork is not mirrored seen from outside).
struct TriangleMap {
  double s_max = 0, s_min = 0, area_m2 = 0, area_texels = 0, orientation = 0;
};

TriangleMap MapOf(const Mesh& m, int t) {
  const Eigen::Vector3i& tri = m.triangles[t];
  const Eigen::Vector3d a = m.vertices[tri[0]].cast<double>(), b = m.vertices[tri[1]].cast<double>(),
                        c = m.vertices[tri[2]].cast<double>();
  const Eigen::Vector3d e1 = b - a, e2 = c - a, n = e1.cross(e2);
  const Eigen::Vector3d x = e1.normalized(), y = n.normalized().cross(x);
  Eigen::Matrix2d P, T;
  P << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
  const double W = m.texture->width, H = m.texture->height;
  auto texel = [&](int k) { return Eigen::Vector2d(m.uvs[tri[k]].x() * W, m.uvs[tri[k]].y() * H); };
  const Eigen::Vector2d t1 = texel(1) - texel(0), t2 = texel(2) - texel(0);
  T << t1.x(), t2.x(), t1.y(), t2.y();
  TriangleMap r;
  r.area_m2 = 0.5 * n.norm();
  r.area_texels = 0.5 * std::abs(T.determinant());
  r.orientation = T.determinant();
  if (r.area_texels < 1e-9) return r;  // a swatch triangle: flat colour
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(T * P.inverse());
  r.s_max = svd.singularValues()(0);
  r.s_min = svd.singularValues()(1);
  return r;
}

// A face of the product: the plane (axis-aligned normal and offset) or the cylinder radius of a triangle.
std::string FaceKey(const Mesh& m, int t) {
  const Eigen::Vector3i& tri = m.triangles[t];
  const Eigen::Vector3f a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  if (std::abs(n[axis]) > 0.999f) {
    return "plane " + std::to_string(axis) + (n[axis] > 0 ? "+" : "-") + std::to_string(std::lround(a[axis] * 1e4));
  }
  return "cylinder " + std::to_string(std::lround(a.head<2>().norm() * 1e4));
}

TEST(ProductTextureTest, EveryFaceMapsUndistortedAtOneTexelDensity) {
  ProductTextureParams params;
  for (const std::string& category : TexturableCategories()) {
    for (int variant = 0; variant < 4; ++variant) {
      SCOPED_TRACE(category + " " + std::to_string(variant));
      auto plain = procedural::MakeCadModel(category, variant, kTextureSeed);
      ASSERT_TRUE(plain.ok());
      auto model = ApplyProductTexture(*plain, params, 3);
      ASSERT_TRUE(model.ok()) << model.status().message();
      const Mesh& m = *model->mesh;
      ASSERT_TRUE(m.texture);
      ASSERT_EQ(m.uvs.size(), m.vertices.size());
      EXPECT_EQ(m.triangles.size(), plain->mesh->triangles.size());
      std::map<std::string, std::pair<double, double>> face_areas;  // key -> (m^2, texels)
      double charted = 0, total = 0;
      for (int t = 0; t < int(m.triangles.size()); ++t) {
        const TriangleMap map = MapOf(m, t);
        total += map.area_m2;
        if (map.area_texels < 1e-9) continue;
        charted += map.area_m2;
        // Cylinder triangles are chords of the unrolled arc: 1 - sin(x)/x < 0.1% at 48 segments.
        EXPECT_NEAR(map.s_max / params.texels_per_m, 1.0, 0.002) << "triangle " << t;
        EXPECT_NEAR(map.s_min / params.texels_per_m, 1.0, 0.002) << "triangle " << t;
        EXPECT_GT(map.orientation, 0) << "triangle " << t << " is mirrored";
        auto& face = face_areas[FaceKey(m, t)];
        face.first += map.area_m2;
        face.second += map.area_texels;
      }
      double lo = 1e30, hi = 0;
      for (const auto& [key, areas] : face_areas) {
        const double density = std::sqrt(areas.second / areas.first);  // texels per metre
        lo = std::min(lo, density), hi = std::max(hi, density);
      }
      EXPECT_LT(hi / lo, 1.003) << face_areas.size() << " faces";
      EXPECT_GE(face_areas.size(), category == "box" ? 6u : 3u);
      EXPECT_GT(charted / total, category == "box" ? 0.999 : 0.6) << "share of the surface under artwork charts";
    }
  }
}

TEST(ProductTextureTest, ArtworkIsUprightOnSideFaces) {
  for (const std::string& category : TexturableCategories()) {
    SCOPED_TRACE(category);
    auto model = ApplyProductTexture(procedural::MakeCadModel(category, 1, kTextureSeed).value(), {}, 5);
    ASSERT_TRUE(model.ok());
    const Mesh& m = *model->mesh;
    int checked = 0;
    for (const Eigen::Vector3i& tri : m.triangles) {
      const Eigen::Vector3f a = m.vertices[tri[0]], b = m.vertices[tri[1]], c = m.vertices[tri[2]];
      if (std::abs((b - a).cross(c - a).normalized().z()) > 1e-3) continue;  // not a side face
      // v (OpenGL: up in the image) grows with z on every side face.
      for (int k = 0; k < 3; ++k) {
        for (int l = 0; l < 3; ++l) {
          const float dz = m.vertices[tri[k]].z() - m.vertices[tri[l]].z();
          const float dv = m.uvs[tri[k]].y() - m.uvs[tri[l]].y();
          if (std::abs(dz) > 1e-4f && std::abs(dv) > 1e-7f) {
            EXPECT_GT(dz * dv, 0);
            ++checked;
          }
        }
      }
    }
    EXPECT_GT(checked, 0);
  }
}

double MeanAbsDifference(const RgbImage& a, const RgbImage& b) {
  if (a.width != b.width || a.height != b.height) return 255;
  double sum = 0;
  for (size_t i = 0; i < a.data.size(); ++i) sum += std::abs(int(a.data[i]) - int(b.data[i]));
  return sum / a.data.size();
}

TEST(ProductTextureTest, LibraryInstancesAreDistinctAndDeterministic) {
  ProductLibrarySpec spec;
  spec.instances_per_category = 5;
  spec.seed = kTextureSeed;
  auto a = MakeProductLibrary(spec);
  auto b = MakeProductLibrary(spec);
  ASSERT_TRUE(a.ok() && b.ok()) << a.status().message();
  ASSERT_EQ(a->size(), 15u);
  for (size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].mesh->texture->data, (*b)[i].mesh->texture->data) << (*a)[i].id;
    EXPECT_EQ((*a)[i].metadata.at("texture"), "product_rich");
    for (size_t j = 0; j < i; ++j) {
      // Same-size textures (variant 0 is the nominal shape) must still carry other artwork.
      EXPECT_GT(MeanAbsDifference(*(*a)[i].mesh->texture, *(*a)[j].mesh->texture), 10)
          << (*a)[i].id << " vs " << (*a)[j].id;
    }
  }
}

TEST(ProductTextureTest, OneProductEqualsItsLibraryEntry) {
  ProductLibrarySpec spec;
  spec.instances_per_category = 3;
  spec.seed = kTextureSeed;
  const auto library = MakeProductLibrary(spec);
  ASSERT_TRUE(library.ok()) << library.status().message();
  const auto can = MakeProduct(spec, "can", 2);
  ASSERT_TRUE(can.ok()) << can.status().message();
  EXPECT_EQ(can->id, (*library)[5].id);
  EXPECT_EQ(can->mesh->texture->data, (*library)[5].mesh->texture->data);
  EXPECT_EQ(can->mesh->vertices.size(), (*library)[5].mesh->vertices.size());
  EXPECT_FALSE(MakeProduct(spec, "mug", 0).ok());
}

// p07 Fig. 7's product families: members share the shape and most of the artwork, their flavour
// panels differ; another family differs as much as any two designs.
TEST(ProductTextureTest, FlavoursOfAFamilyShareShapeAndMostArtwork) {
  ProductLibrarySpec spec;
  spec.categories = {"box"};
  spec.instances_per_category = 4;
  spec.flavours_per_family = 2;
  spec.seed = kTextureSeed;
  const auto lib = MakeProductLibrary(spec);
  ASSERT_TRUE(lib.ok()) << lib.status().message();
  ASSERT_EQ(lib->size(), 4u);
  EXPECT_EQ((*lib)[1].id, "box_01");
  EXPECT_EQ((*lib)[0].metadata.at("family"), "box_family_0");
  EXPECT_EQ((*lib)[1].metadata.at("family"), "box_family_0");
  EXPECT_EQ((*lib)[2].metadata.at("family"), "box_family_1");
  EXPECT_EQ(ProductFamily(spec, "box", 3), "box_family_1");
  EXPECT_EQ((*lib)[0].mesh->vertices, (*lib)[1].mesh->vertices) << "one shape per family";
  const double flavours = MeanAbsDifference(*(*lib)[0].mesh->texture, *(*lib)[1].mesh->texture);
  EXPECT_GT(flavours, 0.0);
  spec.flavours_per_family = 1;
  const auto designs = MakeProductLibrary(spec).value();
  const double other_design = MeanAbsDifference(*designs[0].mesh->texture, *designs[1].mesh->texture);
  EXPECT_LT(flavours, other_design / 3) << "flavours differ in their panels only";
  spec.flavours_per_family = 0;
  EXPECT_FALSE(MakeProductLibrary(spec).ok());
}

TEST(ProductTextureTest, MinimalSubsetHasFarFewerEdges) {
  ProductLibrarySpec spec;
  spec.instances_per_category = 3;
  auto rich = MakeProductLibrary(spec);
  spec.texture.style = ArtworkStyle::kMinimal;
  auto minimal = MakeProductLibrary(spec);
  ASSERT_TRUE(rich.ok() && minimal.ok());
  for (size_t i = 0; i < rich->size(); ++i) {
    SCOPED_TRACE((*rich)[i].id);
    const double r = EdgePixelFraction(*(*rich)[i].mesh->texture);
    const double s = EdgePixelFraction(*(*minimal)[i].mesh->texture);
    // A box carries artwork on every face; on a can or bottle the label band is part of an atlas whose
    // chart borders (common to both styles) give a large share of the edges (measured 0.30-0.59).
    const bool box = (*rich)[i].category == "box";
    EXPECT_LT(s, (box ? 0.25 : 0.7) * r) << "rich " << r << ", minimal " << s;
    EXPECT_EQ((*minimal)[i].metadata.at("texture"), "product_minimal");
  }
}

TEST(ProductTextureTest, BadInputNamesTheProblem) {
  auto mug = procedural::MakeCadModel("mug", 0, kTextureSeed);
  ASSERT_TRUE(mug.ok());
  auto r = ApplyProductTexture(*mug, {}, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("'mug'"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("box, can, bottle"), std::string::npos);
  ProductTextureParams bad;
  bad.texels_per_m = 5;
  auto box = procedural::MakeCadModel("box", 0, kTextureSeed);
  auto s = ApplyProductTexture(*box, bad, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message().rfind("texels_per_m", 0), 0u) << s.status().message();
  ProductLibrarySpec spec;
  spec.categories = {"box", "die"};
  EXPECT_NE(spec.Validate().message().find("categories[1]"), std::string::npos) << spec.Validate().message();
}

}  // namespace
}  // namespace perceptbench::textures
