#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/worlds/surface_textures.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/datasets/worlds/world_test_util.h"
#include "tests/support/test_support.h"

namespace perceptbench::worlds {
namespace {

using testing::DefaultBuilding;

TEST(BuildingTexturesTest, DeterministicPerSeed) {
  const Building& b = DefaultBuilding();
  const SurfaceTextureParams p;
  const TexturedStructure a = TextureStructure(b, p, 3).value();
  const TexturedStructure again = TextureStructure(b, p, 3).value();
  const TexturedStructure other = TextureStructure(b, p, 4).value();
  ASSERT_EQ(a.meshes.size(), again.meshes.size());
  EXPECT_EQ(a.material_of_surface, again.material_of_surface);
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].texture->data, again.meshes[i].texture->data) << a.materials[i].name;
    EXPECT_EQ(a.meshes[i].uvs, again.meshes[i].uvs) << a.materials[i].name;
  }
  EXPECT_NE(a.material_of_surface, other.material_of_surface);
  EXPECT_NE(a.meshes[0].texture->data, other.meshes[0].texture->data);
}

TEST(BuildingTexturesTest, UniqueShareIsExactAndRepeatedDesignsAlias) {
  const Building& b = DefaultBuilding();
  for (double share : {0.0, 0.25, 1.0}) {
    SurfaceTextureParams p;
    p.unique_share = share;
    const TexturedStructure t = TextureStructure(b, p, 1).value();
    ASSERT_GT(t.eligible_wall_faces, 50);
    EXPECT_EQ(t.unique_faces, std::lround(share * t.eligible_wall_faces)) << share;
    int unique_materials = 0, signs = 0, max_repeated = 0;
    for (const SurfaceMaterialInfo& m : t.materials) {
      if (m.unique) {
        ++unique_materials;
        EXPECT_EQ(m.surfaces, 1) << m.name;
        signs += m.material == textures::SurfaceMaterial::kDoorSign;
      } else {
        max_repeated = std::max(max_repeated, m.surfaces);
      }
    }
    EXPECT_EQ(unique_materials, t.unique_faces);
    // Perceptual aliasing: one repeated design covers many quads, in several rooms.
    EXPECT_GT(max_repeated, 40) << share;
    if (share == 1.0) {
      EXPECT_GT(signs, 0);
      EXPECT_LT(signs, unique_materials);
    }
  }
}

TEST(BuildingTexturesTest, UvsAreMetresWithoutStretch) {
  // Every triangle maps to the texture by a similarity: |d uv| * span = |d p| along each edge, and the
  // chart axes are orthogonal, so a texel is a square of 1 / texels_per_m (panels) or tile_m / tile texels.
  const Building& b = DefaultBuilding();
  SurfaceTextureParams p;
  p.unique_share = 0.5;
  const TexturedStructure t = TextureStructure(b, p, 2).value();
  for (size_t m = 0; m < t.meshes.size(); ++m) {
    const Mesh& mesh = t.meshes[m];
    const double span_x = t.materials[m].unique ? mesh.texture->width / p.texels_per_m : p.tile_m;
    const double span_y = t.materials[m].unique ? mesh.texture->height / p.texels_per_m : p.tile_m;
    for (const auto& tri : mesh.triangles) {
      for (int e = 0; e < 3; ++e) {
        const int i = tri[e], j = tri[(e + 1) % 3];
        const Eigen::Vector2f duv = mesh.uvs[j] - mesh.uvs[i];
        const double len_uv = std::hypot(duv.x() * span_x, duv.y() * span_y);
        EXPECT_NEAR(len_uv, (mesh.vertices[j] - mesh.vertices[i]).norm(), 1e-4) << t.materials[m].name;
      }
    }
  }
}

TEST(BuildingTexturesTest, ExportWritesTexturedMeshesThatLoadBack) {
  const Building& b = DefaultBuilding();
  const TexturedStructure t = TextureStructure(b, SurfaceTextureParams{}, 8).value();
  const std::filesystem::path dir = test_support::FreshTempDir("building_textures_export");
  ASSERT_TRUE(ExportTexturedStructure(t, dir.string()).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "materials.json"));
  const Result<Mesh> ceiling = LoadMesh((dir / "ceiling.ply").string());
  ASSERT_TRUE(ceiling.ok()) << ceiling.status().message();
  const SurfaceTextureParams defaults;
  const size_t ceiling_index = defaults.wall_designs + defaults.floor_designs;
  ASSERT_EQ(t.materials[ceiling_index].name, "ceiling");
  EXPECT_EQ(ceiling->triangles.size(), t.meshes[ceiling_index].triangles.size());
  ASSERT_NE(ceiling->texture, nullptr);
  EXPECT_EQ(ceiling->texture->width, 120);
}

// The surface index of the first poster panel of `t` on a face at least 2 m wide, or -1.
int FirstPoster(const TexturedStructure& t, double texels_per_m) {
  for (size_t i = 0; i < t.material_of_surface.size(); ++i) {
    const int m = t.material_of_surface[i];
    if (m >= 0 && t.materials[m].material == textures::SurfaceMaterial::kPoster &&
        t.meshes[m].texture->width >= 2.0 * texels_per_m) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// Texel centroid of the texels far (> 60 summed over channels) from the top-left texel (the paint).
Eigen::Vector2d ArtworkCentroid(const RgbImage& tex) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < tex.height; ++y) {
    for (int x = 0; x < tex.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(int(tex.at(x, y, c)) - int(tex.at(0, 0, c)));
      if (d > 60) sum += Eigen::Vector2d(x + 0.5, y + 0.5), ++n;
    }
  }
  return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(tex.width / 2.0, tex.height / 2.0);
}

TEST(BuildingTexturesTest, RenderedWallShowsItsTexture) {
  setenv("LP_NUM_THREADS", "0", 0);
  auto renderer = CreateOsmesaRenderer();
  ASSERT_TRUE(renderer.ok()) << renderer.status().message();
  const Building& b = DefaultBuilding();
  SurfaceTextureParams p;
  p.unique_share = 1.0;
  const TexturedStructure t = TextureStructure(b, p, 5).value();
  std::vector<RenderItem> items;
  for (const Mesh& mesh : t.meshes) {
    if (mesh.triangles.empty()) continue;
    items.push_back({(*renderer)->Upload(mesh).value(), Pose::Identity(), 1});
  }
  const int s_index = FirstPoster(t, p.texels_per_m);
  ASSERT_GE(s_index, 0);
  const Surface& s = b.surfaces[s_index];
  const Mesh& panel = t.meshes[t.material_of_surface[s_index]];
  const RgbImage& tex = *panel.texture;
  const QuadChart chart = ChartOf(s);
  Eigen::AlignedBox2d box;
  for (const auto& c : s.corners) box.extend(Eigen::Vector2d(c.dot(chart.right), c.dot(chart.up)));
  // 1 m in front of the poster, looking straight at it (the panel's chart origin is box.min()).
  const Eigen::Vector2d art = ArtworkCentroid(tex);
  const Eigen::Vector2d st_art(art.x() / p.texels_per_m, (tex.height - art.y()) / p.texels_per_m);
  const Eigen::Vector3d origin = s.corners[0] - s.corners[0].dot(chart.right) * chart.right -
                                 s.corners[0].dot(chart.up) * chart.up;  // plane point with chart (0, 0)
  const Eigen::Vector3d centre =
      origin + (box.min().x() + st_art.x()) * chart.right + (box.min().y() + st_art.y()) * chart.up;
  const Eigen::Vector3d eye = centre + 1.0 * s.normal;
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  const Pose T = LookAt(eye, centre, Eigen::Vector3d::UnitZ());
  RenderOptions o;
  o.ambient = 1.0f;  // rgb = albedo, so pixels compare with texels directly
  const RenderedView view = (*renderer)->Render(k, T, items, o).value();
  // Expected colour per pixel: the ray's hit on the panel's plane, mapped through the chart to a texel.
  double diff = 0.0, mean = 0.0, sq = 0.0;
  int n = 0;
  for (int v = 20; v < 100; ++v) {
    for (int u = 30; u < 130; ++u) {
      const Eigen::Vector3d dir = T.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double d = (s.corners[0] - eye).dot(s.normal) / dir.dot(s.normal);
      const Eigen::Vector3d hit = eye + d * dir;
      const Eigen::Vector2d st(hit.dot(chart.right) - box.min().x(), hit.dot(chart.up) - box.min().y());
      if ((st.array() < 0).any() || (st.array() > box.sizes().array()).any()) continue;  // off the quad
      const int tx = std::min(tex.width - 1, int(st.x() * p.texels_per_m));
      const int ty = std::clamp(tex.height - 1 - int(st.y() * p.texels_per_m), 0, tex.height - 1);
      for (int c = 0; c < 3; ++c) {
        const double got = view.rgb.at(u, v, c), want = tex.at(tx, ty, c);
        diff += std::abs(got - want);
        mean += got;
        sq += got * got;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 3 * 4000);
  mean /= n;
  const double stddev = std::sqrt(sq / n - mean * mean);
  EXPECT_GT(stddev, 15.0);     // the poster's artwork, not a flat wall colour
  EXPECT_LT(diff / n, 8.0);    // and the texels the chart puts there (bilinear filtering aside)
}

}  // namespace
}  // namespace perceptbench::worlds
