#include "datasets/textures/label_artwork.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace perceptbench::textures {
namespace {

constexpr int kMinSide = 8;     // pixels
constexpr int kMaxSide = 8192;  // pixels

// Saturated and neutral packaging colours, BGR bytes (OpenCV order).
const std::vector<cv::Scalar>& Palette() {
  static const std::vector<cv::Scalar> p = {{40, 40, 200},   {180, 90, 40},   {70, 150, 50},   {40, 190, 230},
                                            {230, 235, 235}, {35, 30, 30},    {30, 120, 240},  {150, 60, 120},
                                            {155, 150, 150}, {60, 200, 140},  {200, 160, 60},  {90, 30, 130},
                                            {20, 80, 150},   {220, 200, 240}, {120, 200, 230}, {100, 100, 40}};
  return p;
}

cv::Scalar PickColour(cv::RNG& rng) { return Palette()[rng.uniform(0, int(Palette().size()))]; }

// A palette colour other than `avoid` (by at least 60 in one channel), so drawn parts stay visible.
cv::Scalar ContrastingColour(cv::RNG& rng, const cv::Scalar& avoid) {
  for (int attempt = 0; attempt < 32; ++attempt) {
    const cv::Scalar c = PickColour(rng);
    const double d = std::max({std::abs(c[0] - avoid[0]), std::abs(c[1] - avoid[1]), std::abs(c[2] - avoid[2])});
    if (d >= 60) return c;
  }
  return avoid[0] + avoid[1] + avoid[2] > 384 ? cv::Scalar(20, 20, 20) : cv::Scalar(245, 245, 245);
}

cv::Rect RandomRect(cv::RNG& rng, const cv::Size& size, double min_frac, double max_frac) {
  const int w = std::max(1, int(size.width * rng.uniform(min_frac, max_frac)));
  const int h = std::max(1, int(size.height * rng.uniform(min_frac, max_frac)));
  const int x = rng.uniform(0, std::max(1, size.width - w + 1)), y = rng.uniform(0, std::max(1, size.height - h + 1));
  return {x, y, w, h};
}

// Pronounceable random words ("brand names", "ingredients").
std::string RandomWord(cv::RNG& rng, int syllables, bool upper) {
  static const char* kSyllables[] = {"ka",  "lo",  "mi", "ra", "to",  "zen", "vi", "qua", "bel", "nor", "sa", "du",
                                     "fre", "pix", "mo", "ti", "gra", "el",  "su", "ron", "ba",  "ly",  "co", "xo"};
  std::string w;
  for (int i = 0; i < syllables; ++i) w += kSyllables[rng.uniform(0, int(std::size(kSyllables)))];
  if (upper) std::transform(w.begin(), w.end(), w.begin(), [](char c) { return char(std::toupper(c)); });
  return w;
}

// Photo-like noise: four octaves of bicubically upsampled uniform noise (a 1/f-like spectrum), mapped
// between two colours with a per-channel tint, in `rect`.
void DrawPhotoNoise(cv::Mat& img, const cv::Rect& rect, cv::RNG& rng) {
  cv::Mat field = cv::Mat::zeros(rect.size(), CV_32FC3);
  double total = 0;
  for (int octave = 0; octave < 4; ++octave) {
    const int cells = 3 << octave;  // noise cells along the longer side
    const double scale = double(cells) / std::max(rect.width, rect.height);
    cv::Mat small(std::max(2, int(std::ceil(rect.height * scale))), std::max(2, int(std::ceil(rect.width * scale))),
                  CV_32FC3);
    rng.fill(small, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(1));
    cv::Mat up;
    cv::resize(small, up, rect.size(), 0, 0, cv::INTER_CUBIC);
    const double weight = 1.0 / (1 << octave);
    field += up * weight;
    total += weight;
  }
  field /= total;
  const cv::Scalar a = PickColour(rng), b = ContrastingColour(rng, a);
  cv::Mat out(rect.size(), CV_32FC3);
  for (int y = 0; y < rect.height; ++y) {
    for (int x = 0; x < rect.width; ++x) {
      const cv::Vec3f t = field.at<cv::Vec3f>(y, x);
      for (int c = 0; c < 3; ++c) {
        const float s = std::clamp(0.6f * t[c] + 0.4f * t[(c + 1) % 3], 0.f, 1.f);
        out.at<cv::Vec3f>(y, x)[c] = float(a[c] + (b[c] - a[c]) * s);
      }
    }
  }
  out.convertTo(img(rect), CV_8UC3);
}

// A logo: a disc with a ring, a star polygon or an ellipse with an inner shape, centred at `c`.
void DrawLogo(cv::Mat& img, const cv::Point& c, int radius, cv::RNG& rng, const cv::Scalar& background) {
  const cv::Scalar fill = ContrastingColour(rng, background), accent = ContrastingColour(rng, fill);
  switch (rng.uniform(0, 3)) {
    case 0:
      cv::circle(img, c, radius, fill, cv::FILLED, cv::LINE_AA);
      cv::circle(img, c, std::max(1, radius * 2 / 3), accent, std::max(1, radius / 6), cv::LINE_AA);
      break;
    case 1: {
      const int points = rng.uniform(5, 9);
      const double phase = rng.uniform(0.0, 2 * M_PI);
      std::vector<cv::Point> star;
      for (int i = 0; i < 2 * points; ++i) {
        const double r = (i % 2 == 0 ? 1.0 : 0.45) * radius, a = phase + M_PI * i / points;
        star.emplace_back(c.x + int(r * std::cos(a)), c.y + int(r * std::sin(a)));
      }
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{star}, fill, cv::LINE_AA);
      cv::circle(img, c, std::max(1, radius / 4), accent, cv::FILLED, cv::LINE_AA);
      break;
    }
    default:
      cv::ellipse(img, c, cv::Size(radius, std::max(1, radius * 3 / 5)), rng.uniform(-30.0, 30.0), 0, 360, fill,
                  cv::FILLED, cv::LINE_AA);
      cv::rectangle(img,
                    cv::Rect(c.x - radius / 3, c.y - radius / 6, std::max(1, 2 * radius / 3), std::max(1, radius / 3)),
                    accent, cv::FILLED, cv::LINE_AA);
  }
}

// `text` in a random Hershey font, scaled to fit `box` (left-aligned, vertically centred).
void DrawFittedText(cv::Mat& img, const std::string& text, const cv::Rect& box, const cv::Scalar& colour,
                    cv::RNG& rng) {
  static const int kFonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                               cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_PLAIN,  cv::FONT_HERSHEY_SCRIPT_SIMPLEX};
  const int font = kFonts[rng.uniform(0, int(std::size(kFonts)))];
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(text, font, 1.0, 1, &baseline);
  const double scale = std::min(box.width / double(unit.width), box.height / double(unit.height + baseline));
  if (scale <= 0.05) return;  // too small to draw legibly
  const int thickness = std::max(1, int(std::round(scale * 1.5)));
  const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  const cv::Point origin(box.x, box.y + (box.height + size.height) / 2 - baseline / 2);
  cv::putText(img, text, origin, font, scale, colour, thickness, cv::LINE_AA);
}

// An EAN-13-shaped barcode (guards, 12 random digits in L / R codes) on a white box at `rect`.
void DrawBarcode(cv::Mat& img, const cv::Rect& rect, cv::RNG& rng) {
  static const char* kLeft[10] = {"0001101", "0011001", "0010011", "0111101", "0100011",
                                  "0110001", "0101111", "0111011", "0110111", "0001011"};
  std::string modules = "101", digits;
  for (int i = 0; i < 12; ++i) {
    const int d = rng.uniform(0, 10);
    digits += char('0' + d);
    std::string code = kLeft[d];
    if (i >= 6) {
      for (char& bit : code) bit = bit == '1' ? '0' : '1';  // R code = complement of L code
    }
    modules += code;
    if (i == 5) modules += "01010";
  }
  modules += "101";  // 95 modules
  cv::rectangle(img, rect, cv::Scalar(250, 250, 250), cv::FILLED);
  const int module = std::max(1, (rect.width - 8) / int(modules.size()));
  const int x0 = rect.x + (rect.width - module * int(modules.size())) / 2;
  const int bar_h = std::max(1, rect.height * 3 / 4);
  for (size_t i = 0; i < modules.size(); ++i) {
    if (modules[i] != '1') continue;
    cv::rectangle(img, cv::Rect(x0 + int(i) * module, rect.y + 2, module, bar_h - 2), cv::Scalar(15, 15, 15),
                  cv::FILLED);
  }
  const cv::Rect text_box(x0, rect.y + bar_h, module * int(modules.size()), rect.height - bar_h);
  if (text_box.height >= 6) DrawFittedText(img, digits, text_box, cv::Scalar(15, 15, 15), rng);
}

// The rich style: base, blocks, a photo patch, a logo, brand and body text, a barcode.
void DrawRich(cv::Mat& img, cv::RNG& rng) {
  const cv::Size size = img.size();
  const cv::Scalar base = PickColour(rng);
  img.setTo(base);
  for (int i = 0, blocks = rng.uniform(1, 4); i < blocks; ++i) {
    cv::rectangle(img, RandomRect(rng, size, 0.2, 0.7), ContrastingColour(rng, base), cv::FILLED);
  }
  DrawPhotoNoise(img, RandomRect(rng, size, 0.3, 0.55), rng);
  const int side = std::min(size.width, size.height);
  const cv::Point logo_centre(rng.uniform(side / 5, std::max(side / 5 + 1, size.width - side / 5)),
                              rng.uniform(side / 5, std::max(side / 5 + 1, size.height / 2)));
  DrawLogo(img, logo_centre, std::max(2, int(side * rng.uniform(0.1, 0.2))), rng, base);
  const cv::Scalar ink = ContrastingColour(rng, base);
  const cv::Rect brand(size.width / 12, int(size.height * rng.uniform(0.35, 0.5)), size.width * 5 / 6,
                       std::max(4, size.height / 6));
  DrawFittedText(img, RandomWord(rng, rng.uniform(2, 4), true), brand, ink, rng);
  const int lines = rng.uniform(2, 6), line_h = std::max(3, size.height / 24);
  for (int i = 0; i < lines; ++i) {
    std::string line;
    for (int w = 0, words = rng.uniform(2, 5); w < words; ++w)
      line += (w ? " " : "") + RandomWord(rng, rng.uniform(1, 4), false);
    const cv::Rect box(size.width / 12, brand.y + brand.height + (i + 1) * line_h * 3 / 2, size.width * 2 / 3, line_h);
    if (box.y + box.height < size.height) DrawFittedText(img, line, box, ink, rng);
  }
  if (size.width >= 120 && size.height >= 60) {
    const cv::Size bar(std::max(104, size.width / 4), std::max(40, size.height / 7));
    const int x = rng.uniform(0, 2) ? size.width - bar.width - 4 : 4;
    DrawBarcode(img, cv::Rect(cv::Point(x, size.height - bar.height - 4), bar), rng);
  }
}

// Lines of small text ("small print") filling `panel` on a light paper colour.
void DrawSmallPrint(cv::Mat& img, const cv::Rect& panel, int lines, cv::RNG& rng) {
  const cv::Scalar paper(232, 236, 236), ink(35, 30, 30);
  cv::rectangle(img, panel, paper, cv::FILLED);
  const int line_h = std::max(3, panel.height / (lines + 1));
  for (int i = 0; i < lines; ++i) {
    std::string line;
    for (int w = 0, words = rng.uniform(3, 6); w < words; ++w) line += (w ? " " : "") + RandomWord(rng, rng.uniform(1, 4), false);
    const cv::Rect box(panel.x + 3, panel.y + line_h / 2 + i * line_h, panel.width - 6, std::max(3, line_h * 4 / 5));
    DrawFittedText(img, line, box, ink, rng);
  }
}

// The dense style: the rich artwork plus the small print of real packaging (an ingredients panel, a
// nutrition table of ruled rows with numbers, a block of small print above the barcode) and a second,
// smaller logo.
void DrawDense(cv::Mat& img, cv::RNG& rng) {
  DrawRich(img, rng);
  const cv::Size size = img.size();
  const cv::Scalar paper(232, 236, 236), ink(35, 30, 30);
  const cv::Rect ingredients(size.width / 2, size.height / 16, size.width * 5 / 12, size.height * 3 / 8);
  DrawSmallPrint(img, ingredients, 14, rng);
  const cv::Rect table(size.width / 2, ingredients.y + ingredients.height + size.height / 24, size.width * 5 / 12,
                       size.height / 4);
  cv::rectangle(img, table, paper, cv::FILLED);
  const int rows = 7, row_h = std::max(3, table.height / rows);
  for (int r = 0; r < rows; ++r) {
    const int y = table.y + r * row_h;
    cv::line(img, {table.x, y}, {table.x + table.width - 1, y}, ink, 1);
    DrawFittedText(img, RandomWord(rng, rng.uniform(2, 4), false), cv::Rect(table.x + 3, y + 2, table.width / 2, row_h - 3), ink, rng);
    const int amount = rng.uniform(1, 999);  // two draws in a fixed order (operands of + are unsequenced)
    const std::string number = std::to_string(amount) + (rng.uniform(0, 2) ? " g" : " %");
    DrawFittedText(img, number, cv::Rect(table.x + table.width * 2 / 3, y + 2, table.width / 3 - 3, row_h - 3), ink, rng);
  }
  DrawSmallPrint(img, cv::Rect(size.width / 24, size.height * 2 / 3, size.width * 5 / 12, size.height / 6), 6, rng);
  const int side = std::min(size.width, size.height);
  DrawLogo(img, cv::Point(size.width / 4, size.height / 6), std::max(2, side / 14), rng, PickColour(rng));
}

// The minimal style: a uniform base colour and, half the time, one full-width horizontal band.
void DrawMinimal(cv::Mat& img, cv::RNG& rng) {
  const cv::Scalar base = PickColour(rng);
  img.setTo(base);
  if (rng.uniform(0, 2) == 0) return;
  const int h = std::max(1, int(img.rows * rng.uniform(0.15, 0.35)));
  const int y = rng.uniform(0, std::max(1, img.rows - h));
  cv::rectangle(img, cv::Rect(0, y, img.cols, h), ContrastingColour(rng, base), cv::FILLED);
}

// A flavour panel (p07 Fig. 7's juice family): a third of the width and a fifth of the height, in the
// lower middle, in its own colour, with a drawing (a logo shape) and a word, all drawn from `rng`.
void DrawFlavourPanel(cv::Mat& img, cv::RNG& rng) {
  const cv::Size size = img.size();
  const cv::Rect panel(size.width / 3, size.height * 3 / 5, std::max(1, size.width / 3), std::max(1, size.height / 5));
  const cv::Scalar colour = PickColour(rng);
  cv::rectangle(img, panel, colour, cv::FILLED);
  const int r = std::max(2, std::min(panel.width / 4, panel.height) * 2 / 5);
  DrawLogo(img, cv::Point(panel.x + panel.width / 4, panel.y + panel.height / 2), r, rng, colour);
  const cv::Rect word(panel.x + panel.width / 2, panel.y + panel.height / 4, panel.width / 2 - 2, std::max(3, panel.height / 2));
  DrawFittedText(img, RandomWord(rng, rng.uniform(2, 4), true), word, ContrastingColour(rng, colour), rng);
}

}  // namespace

Result<RgbImage> MakeLabelArtwork(ArtworkStyle style, int width, int height, uint64_t seed) {
  return MakeFlavouredArtwork(style, width, height, seed, 0);
}

Result<RgbImage> MakeFlavouredArtwork(ArtworkStyle style, int width, int height, uint64_t seed, uint64_t flavour_seed) {
  if (width < kMinSide || height < kMinSide || width > kMaxSide || height > kMaxSide) {
    return InvalidInput("label artwork size " + std::to_string(width) + "x" + std::to_string(height) + " is outside [" +
                        std::to_string(kMinSide) + ", " + std::to_string(kMaxSide) + "]^2 pixels");
  }
  cv::RNG rng(seed);
  cv::Mat bgr(height, width, CV_8UC3);
  if (style == ArtworkStyle::kMinimal) {
    DrawMinimal(bgr, rng);
  } else if (style == ArtworkStyle::kDense) {
    DrawDense(bgr, rng);
  } else {
    DrawRich(bgr, rng);
  }
  if (flavour_seed != 0) {
    cv::RNG flavour(flavour_seed);
    DrawFlavourPanel(bgr, flavour);
  }
  RgbImage out(width, height, 3);
  cv::Mat rgb(height, width, CV_8UC3, out.data.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return out;
}

double EdgePixelFraction(const RgbImage& image) {
  PB_CHECK(image.channels == 3 && !image.empty());
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.data.data()));
  cv::Mat grey, edges;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::Canny(grey, edges, 50, 150);
  return cv::countNonZero(edges) / double(edges.total());
}

}  // namespace perceptbench::textures
