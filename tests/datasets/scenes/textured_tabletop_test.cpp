// Table-top scenes of textured products among untextured distractors (issue 15): procedural products
// (datasets/textures/product_texture.h) and a textured mesh read from a mesh folder (OBJ + MTL + PNG),
// composed by MakeTabletopScene and rendered by the OSMesa renderer with their 2D truth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/scenes/ground_truth.h"
#include "datasets/scenes/tabletop.h"
#include "datasets/textures/product_texture.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/image_truth.h"
#include "tests/datasets/scenes/scene_test_util.h"
#include "tests/support/test_support.h"
#include "tests/support/textured_obj.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

// Three procedural products, one product read back from a mesh folder, and four untextured distractors.
std::vector<CadModel> TexturedTabletopModels() {
  textures::ProductLibrarySpec spec;
  spec.instances_per_category = 1;
  spec.seed = 5;
  std::vector<CadModel> models = textures::MakeProductLibrary(spec).value();  // box_00, can_00, bottle_00
  textures::ProductLibrarySpec folder_spec = spec;
  folder_spec.categories = {"box"};
  folder_spec.seed = 9;
  const fs::path dir = test_support::FreshTempDir("pb_textured_tabletop");
  const CadModel folder_box = textures::MakeProductLibrary(folder_spec).value()[0];
  test_support::WriteTexturedObj(*folder_box.mesh, dir / "Folder Box", "Folder Box", "label.png");
  MeshFolder folder = LoadMeshFolder(dir.string()).value();
  EXPECT_EQ(folder.models.size(), 1u);
  models.push_back(folder.models[0].model);  // id "folder_box"
  for (const std::string category : {"mug", "ball", "bowl", "cup"}) {
    models.push_back(procedural::MakeCadModel(category, 0, 5).value());
  }
  return models;
}

bool IsTextured(const CadModel& m) { return m.mesh->texture != nullptr && !m.mesh->uvs.empty(); }

// Renders objects and table; with `textured` false every mesh is drawn without its texture (vertex colours).
RenderedView RenderTabletop(Renderer& renderer, const Scene& scene, const std::vector<CadModel>& models,
                            const CadModel& table, bool textured, std::vector<RenderItem>* items_out) {
  std::map<std::string, MeshHandle> handles;
  auto handle = [&](const CadModel& m) {
    if (!handles.count(m.id)) {
      Mesh mesh = *m.mesh;
      if (!textured) {
        mesh.texture = nullptr;
        mesh.uvs.clear();
      }
      handles[m.id] = renderer.Upload(mesh).value();
    }
    return handles[m.id];
  };
  std::vector<RenderItem> items;
  for (const ObjectInstance& o : scene.objects) items.push_back({handle(*FindModel(models, o.model_id)), o.T_world_obj, o.instance_id});
  for (const ObjectInstance& s : scene.supports) items.push_back({handle(table), s.T_world_obj, s.instance_id});
  if (items_out) *items_out = items;
  return renderer.Render(CameraIntrinsics::KinectV1(640, 480), scene.T_world_cams[0], items).value();
}

TEST(TexturedTabletopTest, ProductsRestAmongDistractorsAndRenderWithArtworkAndTruth) {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const std::vector<CadModel> models = TexturedTabletopModels();
  ASSERT_EQ(models.size(), 8u);
  int textured_models = 0;
  for (const CadModel& m : models) textured_models += IsTextured(m);
  ASSERT_EQ(textured_models, 4) << "three procedural products and the folder's box carry a texture";
  TabletopSceneParams p;  // every model once, in order; the table is a bit smaller than the default
  p.table_size_x_m = 0.9;
  p.table_size_y_m = 0.6;
  int textured_checked = 0;
  double textured_px = 0, textured_artwork_px = 0;
  for (uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    const Scene scene = MakeTabletopScene(models, p, seed).value();
    ASSERT_EQ(scene.objects.size(), models.size());
    testing::ExpectPhysicallyPlausible(scene, models, p.table_height_m);  // resting, no interpenetration

    auto renderer = CreateOsmesaRenderer().value();
    const CadModel table = MakeTableModel(p);
    std::vector<RenderItem> items;
    const RenderedView with = RenderTabletop(*renderer, scene, models, table, true, &items);
    const RenderedView without = RenderTabletop(*renderer, scene, models, table, false, nullptr);
    ASSERT_EQ(with.mask.data, without.mask.data) << "textures change colours, not coverage";
    const CameraIntrinsics k = with.intrinsics;
    const auto truth = ComputeImageTruth(*renderer, k, scene.T_world_cams[0], items).value();
    std::vector<CadModel> all = models;
    all.push_back(table);
    const auto ray_truth = ComputeGroundTruth(scene, 0, k, all).value();
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const ObjectInstance& o = scene.objects[i];
      SCOPED_TRACE(o.model_id);
      const ObjectImageTruth& t = truth[i];
      ASSERT_EQ(t.instance_id, o.instance_id);
      // 2D truth: the visible mask is the rendered mask's pixels of this object, inside the amodal box.
      int in_mask = 0, differing = 0;
      for (int v = 0; v < k.height; ++v) {
        for (int u = 0; u < k.width; ++u) {
          const bool mine = with.mask.at(u, v) == o.instance_id;
          ASSERT_EQ(t.mask_visible.at(u, v) != 0, mine);
          if (!mine) continue;
          ++in_mask;
          EXPECT_TRUE(t.mask_amodal.at(u, v) != 0);
          EXPECT_TRUE(u >= t.box_visible.u_min && u <= t.box_visible.u_max && v >= t.box_visible.v_min &&
                      v <= t.box_visible.v_max);
          int d = 0;
          for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(with.rgb.at(u, v, c)) - without.rgb.at(u, v, c)));
          differing += d > 10;
        }
      }
      EXPECT_EQ(in_mask, t.px_visible);
      EXPECT_LE(t.px_visible, t.px_amodal);
      if (!t.box_visible.empty()) {
        EXPECT_GE(t.box_visible.u_min, t.box_amodal.u_min);
        EXPECT_LE(t.box_visible.u_max, t.box_amodal.u_max);
      }
      // The GL-free ray-cast truth counts the same pixels up to silhouette rasterisation.
      EXPECT_NEAR(t.px_visible, ray_truth[i].px_count_visib, 20 + 0.03 * ray_truth[i].px_count_visib);
      EXPECT_NEAR(t.px_amodal, ray_truth[i].px_count_all, 20 + 0.03 * ray_truth[i].px_count_all);
      // Artwork: a product's visible pixels differ from its untextured render; a distractor's do not.
      const CadModel& m = *FindModel(models, o.model_id);
      if (!IsTextured(m)) {
        EXPECT_EQ(differing, 0);
      } else if (t.px_visible >= 300) {
        // A product lying on a resting face may turn its plain cap or base to the camera: some artwork
        // in view per product, and a tenth of the textured products' pixels over both scenes.
        ++textured_checked;
        EXPECT_GT(differing, 0) << "no artwork in " << t.px_visible << " pixels";
        textured_px += t.px_visible;
        textured_artwork_px += differing;
      }
    }
  }
  EXPECT_GE(textured_checked, 4) << "enough textured products in view to test their artwork";
  EXPECT_GT(textured_artwork_px, 0.1 * textured_px) << textured_artwork_px << " of " << textured_px << " pixels show artwork";
}

}  // namespace
}  // namespace perceptbench
