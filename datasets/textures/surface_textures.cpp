#include "datasets/textures/surface_textures.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/core/rng.h"
#include "datasets/textures/label_artwork.h"

namespace perceptbench::textures {
namespace {

constexpr int kMinSide = 8;     // texels
constexpr int kMaxSide = 8192;  // texels
constexpr double kPi = 3.14159265358979323846;

// Real sizes (metres): common building dimensions, not from a paper.
constexpr double kBrickW = 0.25, kBrickH = 0.075, kMortar = 0.01;
constexpr double kPlankW = 0.15;
constexpr double kTile = 0.3, kGrout = 0.005;
constexpr double kPosterW = 0.594, kPosterH = 0.841;  // ISO A1, portrait
constexpr double kSignW = 0.3, kSignH = 0.12;
constexpr double kPanelEyeHeight = 1.5;  // centre of posters and signs above the bottom edge

// A uniform value in [0, 1) for integer coordinates (a hash, so patterns repeat exactly with the tile).
double Hash01(uint64_t seed, int64_t a, int64_t b) {
  const uint64_t h = SplitMix64(seed ^ SplitMix64(static_cast<uint64_t>(a) * 0x9E3779B1ull + static_cast<uint64_t>(b)));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// How many pattern units of `unit_m` fit `texels`, at least `min_count`, rounded to a multiple of `multiple`.
int Count(int texels, double texels_per_m, double unit_m, int min_count, int multiple) {
  const int n = static_cast<int>(std::lround(texels / (unit_m * texels_per_m) / multiple)) * multiple;
  return std::max(min_count, n);
}

// A muted wall / floor colour, BGR.
cv::Vec3d BaseColour(cv::RNG& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

void SetPixel(cv::Mat& img, int x, int y, const cv::Vec3d& bgr) {
  img.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(bgr[0]), cv::saturate_cast<uchar>(bgr[1]),
                                      cv::saturate_cast<uchar>(bgr[2]));
}

void DrawPaint(cv::Mat& img, cv::RNG& rng, uint64_t seed) {
  const cv::Vec3d c = BaseColour(rng, 150, 235);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) SetPixel(img, x, y, c * (0.97 + 0.06 * Hash01(seed, x, y)));
  }
}

void DrawBrick(cv::Mat& img, cv::RNG& rng, uint64_t seed, double tpm) {
  const int nx = Count(img.cols, tpm, kBrickW, 1, 1), ny = Count(img.rows, tpm, kBrickH, 2, 2);
  const cv::Vec3d brick(rng.uniform(40, 80), rng.uniform(60, 100), rng.uniform(130, 190));
  const cv::Vec3d mortar = BaseColour(rng, 170, 200);
  const double bw = img.cols / double(nx), bh = img.rows / double(ny), m = std::max(1.0, kMortar * tpm);
  for (int y = 0; y < img.rows; ++y) {
    const int row = static_cast<int>(y / bh);
    const double yin = y - row * bh;
    for (int x = 0; x < img.cols; ++x) {
      const double xs = x + (row % 2) * bw / 2;  // running bond: odd courses shifted by half a brick
      const int col = static_cast<int>(xs / bw) % nx;
      const double xin = xs - std::floor(xs / bw) * bw;
      if (yin < m || xin < m) {
        SetPixel(img, x, y, mortar);
        continue;
      }
      const double tone = 0.8 + 0.4 * Hash01(seed, col, row), grain = 0.94 + 0.12 * Hash01(seed + 1, x, y);
      SetPixel(img, x, y, brick * tone * grain);
    }
  }
}

void DrawWood(cv::Mat& img, cv::RNG& rng, uint64_t seed, double tpm) {
  const int n = Count(img.rows, tpm, kPlankW, 1, 1);
  const cv::Vec3d wood(rng.uniform(40, 90), rng.uniform(90, 140), rng.uniform(140, 200));
  const double ph = img.rows / double(n);
  for (int y = 0; y < img.rows; ++y) {
    const int plank = static_cast<int>(y / ph);
    const double yin = y - plank * ph;
    const int joint = static_cast<int>(Hash01(seed, plank, -1) * img.cols);  // one butt joint per row
    const double tone = 0.75 + 0.5 * Hash01(seed, plank, -2), phase = 2 * kPi * Hash01(seed, plank, -3);
    const int freq = 3 + static_cast<int>(Hash01(seed, plank, -4) * 5);  // grain streaks across the tile
    for (int x = 0; x < img.cols; ++x) {
      if (yin < 1.0 || x == joint) {
        SetPixel(img, x, y, wood * 0.45);
        continue;
      }
      const double grain = 0.9 + 0.1 * std::sin(2 * kPi * freq * yin / ph + phase + 0.6 * std::sin(2 * kPi * x / img.cols));
      SetPixel(img, x, y, wood * tone * grain * (0.96 + 0.08 * Hash01(seed + 1, x, y)));
    }
  }
}

void DrawTiles(cv::Mat& img, cv::RNG& rng, uint64_t seed, double tpm) {
  const int nx = Count(img.cols, tpm, kTile, 1, 1), ny = Count(img.rows, tpm, kTile, 1, 1);
  const cv::Vec3d tile = BaseColour(rng, 90, 230), grout = BaseColour(rng, 60, 120);
  const double tw = img.cols / double(nx), th = img.rows / double(ny), g = std::max(1.0, kGrout * tpm);
  for (int y = 0; y < img.rows; ++y) {
    const int row = static_cast<int>(y / th);
    for (int x = 0; x < img.cols; ++x) {
      const int col = static_cast<int>(x / tw);
      if (y - row * th < g || x - col * tw < g) {
        SetPixel(img, x, y, grout);
        continue;
      }
      const double tone = (col + row) % 2 ? 0.85 : 1.0;  // a checker of two tones
      SetPixel(img, x, y, tile * tone * (0.95 + 0.1 * Hash01(seed, col, row)));
    }
  }
}

// A panel's rectangle of `w_m` x `h_m` metres centred at eye height and at `x_frac` of the width,
// clipped to the image.
cv::Rect PanelRect(const cv::Mat& img, double tpm, double w_m, double h_m, double x_frac) {
  const int w = std::min(img.cols, std::max(4, static_cast<int>(w_m * tpm)));
  const int h = std::min(img.rows, std::max(4, static_cast<int>(h_m * tpm)));
  const int cy = img.rows - static_cast<int>(std::min(kPanelEyeHeight * tpm, img.rows / 2.0));
  const int x = std::clamp(static_cast<int>(x_frac * img.cols) - w / 2, 0, img.cols - w);
  const int y = std::clamp(cy - h / 2, 0, img.rows - h);
  return {x, y, w, h};
}

Status DrawPosters(cv::Mat& img, cv::RNG& rng, uint64_t seed, double tpm) {
  DrawPaint(img, rng, seed);
  const int count = std::max(1, static_cast<int>(img.cols / (3.0 * tpm)));  // one poster per 3 m of wall
  for (int i = 0; i < count; ++i) {
    const cv::Rect r = PanelRect(img, tpm, kPosterW, kPosterH, (i + rng.uniform(0.3, 0.7)) / count);
    if (r.width < kMinSide || r.height < kMinSide) continue;
    PB_ASSIGN_OR_RETURN(RgbImage art, MakeLabelArtwork(ArtworkStyle::kRich, r.width, r.height, SplitMix64(seed + i)));
    cv::Mat rgb(art.height, art.width, CV_8UC3, art.data.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    bgr.copyTo(img(r));
  }
  return Status::Ok();
}

void DrawDoorSign(cv::Mat& img, cv::RNG& rng, uint64_t seed, double tpm, const std::string& text) {
  DrawPaint(img, rng, seed);
  const cv::Rect r = PanelRect(img, tpm, kSignW, kSignH, rng.uniform(0.2, 0.8));
  const bool dark = rng.uniform(0, 2) == 1;
  const cv::Scalar plate = dark ? cv::Scalar(60, 40, 30) : cv::Scalar(235, 235, 230);
  cv::rectangle(img, r, plate, cv::FILLED);
  cv::rectangle(img, r, cv::Scalar(20, 20, 20), std::max(1, r.height / 20));
  const std::string label = text.empty() ? "ROOM" : text;
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 1.0, 1, &baseline);
  const double scale = 0.85 * std::min(r.width / double(unit.width), r.height / double(unit.height + baseline));
  if (scale <= 0.05) return;
  const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const cv::Point origin(r.x + (r.width - size.width) / 2, r.y + (r.height + size.height) / 2);
  cv::putText(img, label, origin, cv::FONT_HERSHEY_SIMPLEX, scale, dark ? cv::Scalar(240, 240, 240) : cv::Scalar(20, 20, 20),
              1, cv::LINE_AA);
}

}  // namespace

bool IsRepeatedMaterial(SurfaceMaterial m) { return m != SurfaceMaterial::kPoster && m != SurfaceMaterial::kDoorSign; }

Result<RgbImage> MakeSurfaceTexture(SurfaceMaterial material, int width, int height, double texels_per_m,
                                    uint64_t seed, const std::string& text) {
  if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide) {
    return InvalidInput("surface texture size " + std::to_string(width) + "x" + std::to_string(height) +
                        " is outside [" + std::to_string(kMinSide) + ", " + std::to_string(kMaxSide) + "]^2 texels");
  }
  if (!(texels_per_m >= 10.0 && texels_per_m <= 10000.0)) return InvalidInput("texels_per_m: must be in [10, 10000]");
  cv::RNG rng(seed);
  cv::Mat bgr(height, width, CV_8UC3);
  switch (material) {
    case SurfaceMaterial::kPaint: DrawPaint(bgr, rng, seed); break;
    case SurfaceMaterial::kBrick: DrawBrick(bgr, rng, seed, texels_per_m); break;
    case SurfaceMaterial::kWood: DrawWood(bgr, rng, seed, texels_per_m); break;
    case SurfaceMaterial::kTiles: DrawTiles(bgr, rng, seed, texels_per_m); break;
    case SurfaceMaterial::kPoster: PB_RETURN_IF_ERROR(DrawPosters(bgr, rng, seed, texels_per_m)); break;
    case SurfaceMaterial::kDoorSign: DrawDoorSign(bgr, rng, seed, texels_per_m, text); break;
  }
  RgbImage out(width, height, 3);
  cv::Mat rgb(height, width, CV_8UC3, out.data.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return out;
}

}  // namespace perceptbench::textures
