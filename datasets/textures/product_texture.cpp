#include "datasets/textures/product_texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "datasets/core/param_checks.h"
#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"

namespace perceptbench::textures {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kGeomEps = 1e-5;          // metres: vertices this close share a radius or a plane
constexpr double kAxisAligned = 1 - 1e-6;  // |n . axis| above this: a plane chart's normal
constexpr int kSwatchTexels = 4;           // side of a swatch's uniform patch, texels
constexpr int kMaxAtlasSide = 8192;        // texels
constexpr int kMaxInstances = 2000;  // a 3500-product catalogue in three categories (p07 Table I)

enum class ChartKind { kPlane, kCylinder, kSwatch };

// One chart: its parameters, its extent in chart coordinates (u right, v up, metres) and its place in
// the atlas (texels, gutter included).
struct Chart {
  ChartKind kind = ChartKind::kSwatch;
  Vector3d normal = Vector3d::Zero(), right = Vector3d::Zero(), up = Vector3d::Zero();  // plane
  double offset = 0;                                                                    // plane: n . p
  double radius = 0;                                                                    // cylinder
  Vector3f colour = Vector3f::Zero();                                                   // swatch
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min, v_min = u_min, v_max = -u_min;
  int x = 0, y = 0, width = 0, height = 0;
  std::vector<int> triangles;
};

struct Charting {
  std::vector<Chart> charts;
  std::vector<int> chart_of;                    // per triangle
  std::vector<std::array<Vector2d, 3>> coords;  // per triangle corner, chart coordinates (m)
  std::vector<std::array<bool, 3>> wrapped;     // per corner: theta shifted by 2 pi (cylinder seam)
};

Vector3d Corner(const Mesh& m, int t, int k) { return m.vertices[m.triangles[t][k]].cast<double>(); }

Vector3f TriangleColour(const Mesh& m, int t) {
  if (m.colors.empty()) return Vector3f::Constant(0.7f);
  Vector3f c = Vector3f::Zero();
  for (int k = 0; k < 3; ++k) c += m.colors[m.triangles[t][k]];
  return c / 3.0f;
}

// Angle (radians) a triangle spans around the z axis, seam-aware.
double AngularSpan(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  double span = 0;
  for (const auto& [p, q] : {std::make_pair(a, b), std::make_pair(b, c), std::make_pair(c, a)}) {
    span = std::max(span, std::abs(std::remainder(std::atan2(p.y(), p.x()) - std::atan2(q.y(), q.x()), 2 * M_PI)));
  }
  return span;
}

// The chart a triangle belongs to (appended when new): an axis-aligned plane, else a cylinder (all
// vertices at one radius, a vertical face spanning < 45 degrees: a chord of a revolution body, not a
// box face whose corners happen to share a radius), else a swatch.
int FindOrAddChart(const Mesh& m, int t, std::vector<Chart>* charts) {
  const Vector3d a = Corner(m, t, 0), b = Corner(m, t, 1), c = Corner(m, t, 2);
  const Vector3d n = (b - a).cross(c - a).normalized();
  const double ra = a.head<2>().norm(), rb = b.head<2>().norm(), rc = c.head<2>().norm();
  Chart chart;
  if (n.cwiseAbs().maxCoeff() > kAxisAligned) {
    chart.kind = ChartKind::kPlane;
    chart.normal = n;
    chart.offset = n.dot(a);
    chart.up = std::abs(n.z()) < 0.5 ? Vector3d::UnitZ() : Vector3d::UnitY();
    chart.right = chart.up.cross(n).normalized();
    chart.up = n.cross(chart.right);
  } else if (std::abs(n.z()) < 1e-3 && ra > 1e-4 && std::abs(ra - rb) < kGeomEps && std::abs(ra - rc) < kGeomEps &&
             AngularSpan(a, b, c) < M_PI / 4) {
    chart.kind = ChartKind::kCylinder;
    chart.radius = ra;
  } else {
    chart.kind = ChartKind::kSwatch;
    chart.colour = TriangleColour(m, t);
  }
  for (size_t i = 0; i < charts->size(); ++i) {
    const Chart& o = (*charts)[i];
    if (o.kind != chart.kind) continue;
    const bool same = chart.kind == ChartKind::kCylinder ? std::abs(o.radius - chart.radius) < kGeomEps
                      : chart.kind == ChartKind::kPlane
                          ? o.normal.dot(chart.normal) > kAxisAligned && std::abs(o.offset - chart.offset) < kGeomEps
                          : (o.colour - chart.colour).cwiseAbs().maxCoeff() < 0.5f / 255;
    if (same) return int(i);
  }
  charts->push_back(chart);
  return int(charts->size()) - 1;
}

// Chart coordinates (metres) of a triangle's corners; a cylinder triangle across theta = 0 gets
// theta + 2 pi on its corners below pi (one side of the seam).
void ChartCoordinates(const Mesh& m, int t, const Chart& chart, std::array<Vector2d, 3>* uv,
                      std::array<bool, 3>* wrapped) {
  wrapped->fill(false);
  if (chart.kind == ChartKind::kSwatch) {
    uv->fill(Vector2d::Zero());
    return;
  }
  if (chart.kind == ChartKind::kPlane) {
    for (int k = 0; k < 3; ++k) (*uv)[k] = {Corner(m, t, k).dot(chart.right), Corner(m, t, k).dot(chart.up)};
    return;
  }
  std::array<double, 3> theta;
  for (int k = 0; k < 3; ++k) {
    const Vector3d p = Corner(m, t, k);
    theta[k] = std::atan2(p.y(), p.x());
    if (theta[k] < 0) theta[k] += 2 * M_PI;
  }
  const bool across_seam =
      *std::max_element(theta.begin(), theta.end()) - *std::min_element(theta.begin(), theta.end()) > M_PI;
  for (int k = 0; k < 3; ++k) {
    if (across_seam && theta[k] < M_PI) {
      theta[k] += 2 * M_PI;
      (*wrapped)[k] = true;
    }
    (*uv)[k] = {chart.radius * theta[k], Corner(m, t, k).z()};
  }
}

Charting MakeCharts(const Mesh& m) {
  Charting c;
  const int n = int(m.triangles.size());
  c.chart_of.resize(n);
  c.coords.resize(n);
  c.wrapped.resize(n);
  for (int t = 0; t < n; ++t) {
    const int id = FindOrAddChart(m, t, &c.charts);
    Chart& chart = c.charts[id];
    c.chart_of[t] = id;
    chart.triangles.push_back(t);
    ChartCoordinates(m, t, chart, &c.coords[t], &c.wrapped[t]);
    for (const Vector2d& p : c.coords[t]) {
      chart.u_min = std::min(chart.u_min, p.x());
      chart.u_max = std::max(chart.u_max, p.x());
      chart.v_min = std::min(chart.v_min, p.y());
      chart.v_max = std::max(chart.v_max, p.y());
    }
  }
  for (Chart& chart : c.charts) {
    if (chart.kind == ChartKind::kCylinder) chart.u_min = 0;  // the artwork starts at theta = 0
  }
  return c;
}

// Shelf packing (tallest first) into a width of ~1.15 sqrt(total area); sets Chart::x/y/width/height.
Status PackCharts(const ProductTextureParams& p, std::vector<Chart>* charts, int* atlas_w, int* atlas_h) {
  double area = 0;
  int widest = 0;
  for (Chart& c : *charts) {
    const int content_w =
        c.kind == ChartKind::kSwatch ? kSwatchTexels : int(std::ceil((c.u_max - c.u_min) * p.texels_per_m)) + 1;
    const int content_h =
        c.kind == ChartKind::kSwatch ? kSwatchTexels : int(std::ceil((c.v_max - c.v_min) * p.texels_per_m)) + 1;
    c.width = content_w + 2 * p.gutter_texels;
    c.height = content_h + 2 * p.gutter_texels;
    area += double(c.width) * c.height;
    widest = std::max(widest, c.width);
  }
  std::vector<int> order(charts->size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return (*charts)[a].height > (*charts)[b].height; });
  const int width = std::max(widest, int(std::ceil(1.15 * std::sqrt(area))));
  int x = 0, y = 0, row_h = 0;
  for (int i : order) {
    Chart& c = (*charts)[i];
    if (x + c.width > width) {
      x = 0;
      y += row_h;
      row_h = 0;
    }
    c.x = x;
    c.y = y;
    x += c.width;
    row_h = std::max(row_h, c.height);
  }
  *atlas_w = width;
  *atlas_h = y + row_h;
  if (*atlas_w > kMaxAtlasSide || *atlas_h > kMaxAtlasSide) {
    return InvalidInput("product texture atlas " + std::to_string(*atlas_w) + "x" + std::to_string(*atlas_h) +
                        " exceeds " + std::to_string(kMaxAtlasSide) + " texels a side; lower texels_per_m");
  }
  return Status::Ok();
}

cv::Scalar ColourBytes(const Vector3f& linear) {
  auto byte = [](float v) { return std::round(255.0 * std::clamp(v, 0.f, 1.f)); };
  return {byte(linear.x()), byte(linear.y()), byte(linear.z())};  // RGB order (the atlas is RGB)
}

// Texel position (x right, y down, content origin) of chart coordinates, continuous: texel i spans [i, i + 1).
cv::Point2d ChartTexel(const Chart& c, const Vector2d& uv, double texels_per_m) {
  return {(uv.x() - c.u_min) * texels_per_m, (c.v_max - uv.y()) * texels_per_m};
}

// The v range (metres) of the label band of a cylinder chart: the contiguous same-coloured triangles
// around its middle height.
std::pair<double, double> LabelBand(const Mesh& m, const Charting& ch, const Chart& c) {
  const double mid = 0.5 * (c.v_min + c.v_max);
  auto range = [&](int t) {
    double lo = ch.coords[t][0].y(), hi = lo;
    for (const Vector2d& p : ch.coords[t]) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
    return std::make_pair(lo, hi);
  };
  int seed_triangle = c.triangles.front();
  for (int t : c.triangles) {
    if (range(t).first <= mid && range(t).second >= mid) seed_triangle = t;
  }
  const Vector3f colour = TriangleColour(m, seed_triangle);
  auto [lo, hi] = range(seed_triangle);
  for (bool grown = true; grown;) {
    grown = false;
    for (int t : c.triangles) {
      const auto [a, b] = range(t);
      if ((TriangleColour(m, t) - colour).cwiseAbs().maxCoeff() > 0.5f / 255) continue;
      if (a <= hi + kGeomEps && b >= lo - kGeomEps && (a < lo - kGeomEps || b > hi + kGeomEps)) {
        lo = std::min(lo, a), hi = std::max(hi, b), grown = true;
      }
    }
  }
  return {lo, hi};
}

}  // namespace
namespace {

// A chart's content (no gutter), RGB: its triangles in their vertex colours, and artwork over
// `label` = (v_lo, v_hi) metres when label.first < label.second (the whole chart for a plane).
cv::Mat PaintChart(const Mesh& m, const Charting& ch, const Chart& c, std::pair<double, double> label,
                   const ProductTextureParams& p, uint64_t seed, uint64_t flavour_seed) {
  const double d = p.texels_per_m;
  cv::Mat content(c.height - 2 * p.gutter_texels, c.width - 2 * p.gutter_texels, CV_8UC3,
                  ColourBytes(TriangleColour(m, c.triangles.front())));
  for (int t : c.triangles) {
    cv::Point pts[3];
    for (int k = 0; k < 3; ++k) {  // fillConvexPoly samples texel centres: shift by half a texel
      const cv::Point2d q = ChartTexel(c, ch.coords[t][k], d) - cv::Point2d(0.5, 0.5);
      pts[k] = cv::Point(int(std::lround(q.x * 16)), int(std::lround(q.y * 16)));
    }
    cv::fillConvexPoly(content, pts, 3, ColourBytes(TriangleColour(m, t)), cv::LINE_8, /*shift=*/4);
  }
  if (!(label.first < label.second)) return content;
  const int row0 = std::clamp(int(std::floor((c.v_max - label.second) * d)), 0, content.rows);
  const int row1 = std::clamp(int(std::ceil((c.v_max - label.first) * d)), row0, content.rows);
  // A cylinder's artwork spans one turn (its columns past 2 pi r are the wrap margin).
  const int art_w = c.kind == ChartKind::kCylinder ? int(std::lround(2 * M_PI * c.radius * d)) : content.cols;
  if (row1 - row0 < 8 || art_w < 8) return content;  // too small to carry artwork
  Result<RgbImage> art = MakeFlavouredArtwork(p.style, art_w, row1 - row0, seed, flavour_seed);
  PB_CHECK(art.ok()) << art.status().message();
  const cv::Mat art_mat(art->height, art->width, CV_8UC3, art->data.data());
  for (int x = 0; x < content.cols; ++x) {
    art_mat.col(x % art_w).copyTo(content(cv::Range(row0, row1), cv::Range(x, x + 1)));
  }
  return content;
}

// Index of the chart carrying a revolution body's label: its largest-radius cylinder (-1 if none).
int LabelChart(const std::vector<Chart>& charts) {
  int best = -1;
  for (size_t i = 0; i < charts.size(); ++i) {
    if (charts[i].kind != ChartKind::kCylinder) continue;
    if (best < 0 || charts[i].radius > charts[best].radius) best = int(i);
  }
  return best;
}

std::shared_ptr<RgbImage> BuildAtlas(const Mesh& m, const Charting& ch, bool artwork_on_planes, int width, int height,
                                     const ProductTextureParams& p, uint64_t seed, uint64_t flavour_seed) {
  auto atlas = std::make_shared<RgbImage>(width, height, 3, uint8_t{128});
  cv::Mat out(height, width, CV_8UC3, atlas->data.data());
  const int label_chart = artwork_on_planes ? -1 : LabelChart(ch.charts);
  const int g = p.gutter_texels;
  for (size_t i = 0; i < ch.charts.size(); ++i) {
    const Chart& c = ch.charts[i];
    const cv::Rect rect(c.x, c.y, c.width, c.height);
    if (c.kind == ChartKind::kSwatch) {
      out(rect).setTo(ColourBytes(c.colour));
      continue;
    }
    std::pair<double, double> label(0, 0);
    if (c.kind == ChartKind::kPlane && artwork_on_planes) label = {c.v_min, c.v_max};
    if (int(i) == label_chart) label = LabelBand(m, ch, c);
    const uint64_t chart_flavour = flavour_seed == 0 ? 0 : SplitMix64(flavour_seed ^ SplitMix64(i + 1)) | 1;
    const cv::Mat content = PaintChart(m, ch, c, label, p, SplitMix64(seed ^ SplitMix64(i + 1)), chart_flavour);
    cv::Mat padded;
    cv::copyMakeBorder(content, padded, g, g, g, g, cv::BORDER_REPLICATE);
    padded.copyTo(out(rect));
  }
  return atlas;
}

// The mesh re-indexed per (vertex, chart, seam side), with uvs into the atlas (OpenGL convention).
Mesh WeldTextured(const Mesh& m, const Charting& ch, int width, int height, const ProductTextureParams& p) {
  Mesh out;
  std::map<std::tuple<int, int, bool>, int> index;
  const double g = p.gutter_texels;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Chart& c = ch.charts[ch.chart_of[t]];
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      const int v = m.triangles[t][k];
      const auto key = std::make_tuple(v, ch.chart_of[t], ch.wrapped[t][k]);
      auto it = index.find(key);
      if (it == index.end()) {
        const cv::Point2d q = c.kind == ChartKind::kSwatch ? cv::Point2d(0.5 * kSwatchTexels, 0.5 * kSwatchTexels)
                                                           : ChartTexel(c, ch.coords[t][k], p.texels_per_m);
        out.vertices.push_back(m.vertices[v]);
        if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
        if (!m.colors.empty()) out.colors.push_back(m.colors[v]);
        out.uvs.emplace_back(float((c.x + g + q.x) / width), float(1.0 - (c.y + g + q.y) / height));
        it = index.emplace(key, int(out.vertices.size()) - 1).first;
      }
      tri[k] = it->second;
    }
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace

Status ProductTextureParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("texels_per_m", texels_per_m, 100, 20000));
  return params::RequireInRange("gutter_texels", gutter_texels, 1, 64);
}

std::vector<std::string> TexturableCategories() { return {"box", "can", "bottle"}; }

Result<CadModel> ApplyProductTexture(const CadModel& model, const ProductTextureParams& params, uint64_t seed,
                                     uint64_t flavour_seed) {
  PB_RETURN_IF_ERROR(params.Validate());
  const std::vector<std::string> categories = TexturableCategories();
  if (std::find(categories.begin(), categories.end(), model.category) == categories.end()) {
    return InvalidInput("product texture: category '" + model.category + "' of " + model.id +
                        " has no texture mapping; valid: box, can, bottle");
  }
  PB_CHECK(model.mesh != nullptr);
  const Mesh& mesh = *model.mesh;
  Charting charting = MakeCharts(mesh);
  int width = 0, height = 0;
  PB_RETURN_IF_ERROR(PackCharts(params, &charting.charts, &width, &height).WithContext(model.id));
  auto textured = std::make_shared<Mesh>(WeldTextured(mesh, charting, width, height, params));
  textured->texture = BuildAtlas(mesh, charting, model.category == "box", width, height, params, seed, flavour_seed);
  PB_RETURN_IF_ERROR(textured->Validate().WithContext("product texture of " + model.id));
  CadModel out = model;
  out.mesh = std::move(textured);
  std::string style;
  for (const auto& [value, name] : EnumNames(ArtworkStyle{})) {
    if (value == params.style) style = name;
  }
  out.metadata["texture"] = "product_" + style;
  out.metadata["texels_per_m"] = params::FormatNumber(params.texels_per_m);
  out.metadata["texture_charts"] = std::to_string(charting.charts.size());
  out.metadata["texture_size"] = std::to_string(width) + "x" + std::to_string(height);
  return out;
}

Status ProductLibrarySpec::Validate() const {
  const std::vector<std::string> valid = TexturableCategories();
  for (size_t i = 0; i < categories.size(); ++i) {
    if (std::find(valid.begin(), valid.end(), categories[i]) == valid.end()) {
      return params::FieldError("categories[" + std::to_string(i) + "]",
                                "unknown texturable category \"" + categories[i] + "\"; valid: box, can, bottle");
    }
  }
  if (categories.empty()) return params::FieldError("categories", "must not be empty");
  PB_RETURN_IF_ERROR(params::RequireInRange("instances_per_category", instances_per_category, 1, kMaxInstances));
  PB_RETURN_IF_ERROR(params::RequireInRange("flavours_per_family", flavours_per_family, 1, 50));
  return params::Nested("texture", texture.Validate());
}

namespace {

Result<CadModel> MakeValidatedProduct(const ProductLibrarySpec& spec, const std::string& category, int variant) {
  const int flavours = spec.flavours_per_family;
  if (flavours == 1) {
    PB_ASSIGN_OR_RETURN(const CadModel plain, procedural::MakeCadModel(category, variant, spec.seed));
    return ApplyProductTexture(plain, spec.texture, StreamSeed(spec.seed, plain.id, "product_texture"));
  }
  // A family: the shape and artwork of its first member's procedural variant, a flavour panel of its own.
  PB_ASSIGN_OR_RETURN(const CadModel shape, procedural::MakeCadModel(category, variant / flavours, spec.seed));
  const std::string id = procedural::CadModelId(category, variant);
  PB_ASSIGN_OR_RETURN(CadModel textured, ApplyProductTexture(shape, spec.texture,
                                                             StreamSeed(spec.seed, shape.id, "product_texture"),
                                                             StreamSeed(spec.seed, id, "flavour") | 1));
  textured.metadata["family"] = ProductFamily(spec, category, variant);
  textured.id = id;
  return textured;
}

}  // namespace

Result<std::vector<CadModel>> MakeProductLibrary(const ProductLibrarySpec& spec) {
  PB_RETURN_IF_ERROR(spec.Validate().WithContext("ProductLibrarySpec"));
  std::vector<CadModel> models;
  for (const std::string& category : spec.categories) {
    for (int v = 0; v < spec.instances_per_category; ++v) {
      PB_ASSIGN_OR_RETURN(CadModel textured, MakeValidatedProduct(spec, category, v));
      models.push_back(std::move(textured));
    }
  }
  return models;
}

std::string ProductFamily(const ProductLibrarySpec& spec, const std::string& category, int variant) {
  return category + "_family_" + std::to_string(variant / spec.flavours_per_family);
}

Result<CadModel> MakeProduct(const ProductLibrarySpec& spec, const std::string& category, int variant) {
  PB_RETURN_IF_ERROR(spec.Validate().WithContext("ProductLibrarySpec"));
  return MakeValidatedProduct(spec, category, variant);
}

}  // namespace perceptbench::textures
