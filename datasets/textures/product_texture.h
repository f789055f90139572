// Product textures for the procedural CAD library's boxes, cans and bottles (issue 15): a texture
// atlas with seeded label artwork (label_artwork.h) and a UV mapping that keeps the artwork
// undistorted on every face, i.e. every charted triangle maps to the atlas by a similarity with the
// same scale, ProductTextureParams::texels_per_m, so a texel covers the same square of surface on
// every face (no stretch, no shear, equal density across faces).
//
// Charts (model frame, metres; the library's revolution bodies have their axis on the model's z axis):
//   plane     coplanar triangles with one normal n (the box's six faces, a can's lid and bottom ring):
//             orthographic, chart "up" = +z for faces whose normal is not vertical, else +y; chart
//             "right" = up x n, so the artwork reads correctly seen from outside (not mirrored);
//   cylinder  vertical triangles spanning < 45 degrees whose vertices all lie at one distance r from the
//             z axis (a can's body, a bottle's body, neck and cap): unrolled, u = r * theta (arc length, theta from +x towards
//             +y), v = z; the seam at theta = 0 is split, the atlas holds a wrap margin;
//   swatch    every other triangle (bevels, rims, a bottle's shoulder: surfaces no isometric chart of
//             this kind fits): all three uvs at the centre of a small uniform patch of the triangle's
//             vertex colour, i.e. a flat colour, zero texel density.
// Artwork: on every plane chart of a box; on a can or bottle, on its label band: the contiguous run of
// same-coloured triangles around the middle height of its largest-radius cylinder chart (the can's
// printed body, the bottle's label). Other charted texels carry the triangle's vertex colour.
// Texture bytes are the albedo the renderer reads (colour byte = round(255 * linear vertex colour),
// so the unprinted parts render as the untextured model does). UVs: OpenGL / OBJ convention.
// Charts are shelf-packed with a gutter of replicated border texels (mipmap bleeding stays inside).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "datasets/textures/label_artwork.h"

namespace perceptbench::textures {

struct ProductTextureParams {
  ArtworkStyle style = ArtworkStyle::kRich;
  // Surface resolution, texels per metre: 2000 = 0.5 mm texels, finer than a 640 x 480 Kinect-v1
  // pixel (1.0 mm at 0.5 m), so renders at table-top range minify (mipmaps). Not from a paper.
  double texels_per_m = 2000.0;
  int gutter_texels = 4;  // replicated border around every chart, texels
  /// Names the bad field (texels_per_m in [100, 20000], gutter_texels in [1, 64]).
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("style", style);
    f("texels_per_m", texels_per_m);
    f("gutter_texels", gutter_texels);
  }
};

/// The CAD categories ApplyProductTexture accepts: box, can, bottle.
std::vector<std::string> TexturableCategories();

/// `model` with its mesh textured: the mesh is re-indexed (vertices split at chart borders and the
/// cylinder seams; positions, normals and colours copied), Mesh::uvs and Mesh::texture set; metadata
/// "texture" = "product_<style>", "texels_per_m", "texture_charts". A pure function of (model, params,
/// seed). InvalidInput for a category outside TexturableCategories() (listing them), invalid params,
/// or an atlas over 8192 texels a side (lower texels_per_m).
/// flavour_seed != 0 paints a flavour panel over every artwork (MakeFlavouredArtwork; each chart's
/// panel seeded from it), the rest of the texture unchanged.
Result<CadModel> ApplyProductTexture(const CadModel& model, const ProductTextureParams& params, uint64_t seed,
                                     uint64_t flavour_seed = 0);

/// A library of textured products: variants 0 .. n-1 of each category (procedural::MakeCadModel with
/// `seed`), each textured with ApplyProductTexture(StreamSeed(seed, model id, "product_texture")), so
/// every instance has its own artwork.
struct ProductLibrarySpec {
  std::vector<std::string> categories = {"box", "can", "bottle"};  // each in TexturableCategories()
  int instances_per_category = 10;                                 // [1, 2000]
  // Product families (paper p07 Fig. 7: juices of one make in several flavours): variants v of a
  // category form families of this many consecutive products, each with the shape and artwork of
  // procedural variant v / flavours_per_family and a flavour panel of its own (seeded by its id);
  // id "box_0007" as always, metadata "family" (ProductFamily). 1 = every product its own design. [1, 50]
  int flavours_per_family = 1;
  uint64_t seed = 0;
  ProductTextureParams texture;
  /// Names the bad field.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("categories", categories);
    f("instances_per_category", instances_per_category);
    f("flavours_per_family", flavours_per_family);
    f("seed", seed);
    f("texture", texture);
  }
};

/// Category-major, like procedural::MakeCadLibrary; model ids as there ("box_03").
Result<std::vector<CadModel>> MakeProductLibrary(const ProductLibrarySpec& spec);

/// The family of variant `variant` of `category`: "<category>_family_<variant / flavours_per_family>".
std::string ProductFamily(const ProductLibrarySpec& spec, const std::string& category, int variant);

/// One entry of MakeProductLibrary(spec): variant `variant` of `category`, the same bytes, made alone
/// (a catalogue of thousands of products holds one textured model at a time). Spec errors as there.
Result<CadModel> MakeProduct(const ProductLibrarySpec& spec, const std::string& category, int variant);

}  // namespace perceptbench::textures
