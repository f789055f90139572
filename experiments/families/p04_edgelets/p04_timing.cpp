#include "experiments/families/p04_edgelets/p04_timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "datasets/core/check.h"
#include "experiments/evaluators/detection_metrics.h"

namespace perceptbench::experiments::p04 {
namespace {

using Clock = std::chrono::steady_clock;
using ::perceptbench::p04::EdgeletDetector;
using ::perceptbench::p04::FrameMatch;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

evaluators::Box2d ToBox(const ImageBox& b) { return {b.x_min, b.y_min, b.x_max, b.y_max}; }

}  // namespace

Result<TimedSearch> RunTimedSearch(const EdgeletDetector& detector, const Sample& image,
                                   const std::vector<TruthBox>& truth, const TimedSearchSettings& settings,
                                   uint64_t seed) {
  TimedSearch out;
  const auto t0 = Clock::now();
  PB_ASSIGN_OR_RETURN(std::vector<::perceptbench::p04::Edgelet> edgelets, detector.ImageEdgelets(image));
  out.edgelets_ms = MsSince(t0);
  out.edgelets = int(edgelets.size());
  EdgeletDetector::SearchControl control;
  control.max_pairs = settings.max_pairs;
  // The frame's budget covers the line detector too: the search gets what is left of it (at least a microsecond, so a
  // spent budget is not read as "no budget").
  if (settings.budget_ms > 0) control.time_budget_ms = std::max(1e-3, settings.budget_ms - out.edgelets_ms);
  const int width = image.rgb.width, height = image.rgb.height;
  control.stop_after = [&](const FrameMatch& m) {
    ScoredMatch s{detector.MatchLabel(m), detector.MatchBox(m, width, height), -1, m.pairs_tried, m.search_ms};
    double best = settings.iou_threshold;
    for (size_t t = 0; t < truth.size() && s.box; ++t) {
      if (truth[t].label != s.label) continue;
      const double iou = evaluators::IntersectionOverUnion(ToBox(*s.box), ToBox(truth[t].box));
      if (iou >= best) best = iou, s.truth = int(t);
    }
    if (s.truth >= 0 && out.first_correct < 0) out.first_correct = int(out.matches.size());
    out.matches.push_back(std::move(s));
    return settings.stop_at_first_correct && out.first_correct >= 0;
  };
  if (image.rgb.width == 0 || edgelets.empty()) return out;  // nothing to search: an ok frame without detections
  const auto t1 = Clock::now();
  out.stats = detector.SearchEdgelets(edgelets, seed, control).stats;
  out.search_ms = MsSince(t1);
  return out;
}

LibraryFootprint Footprint(const EdgeletDetector& detector) {
  LibraryFootprint out;
  for (const ::perceptbench::p04::PathLibrary& lib : detector.Libraries()) {
    for (const auto& [key, entries] : lib.table) out.entries += int64_t(entries.size());
    out.bytes += 8.0 * double(lib.table.size() + lib.prefixes.size()) + 4.0 * double(lib.tuples.size());
  }
  out.bytes += 8.0 * double(out.entries);
  for (const ::perceptbench::p04::ViewModel& v : detector.Views()) out.bytes += 24.0 * double(v.edgelets.size());
  return out;
}

std::string EncodeTruth(const std::vector<TruthBox>& truth, const std::vector<bool>& ignored) {
  PB_CHECK(truth.size() == ignored.size());
  std::string out;
  for (size_t i = 0; i < truth.size(); ++i)
    out += (out.empty() ? "" : ";") + truth[i].label + (ignored[i] ? " 1" : " 0");
  return out;
}

std::string EncodeMatches(const std::vector<ScoredMatch>& matches) {
  std::string out;
  for (const ScoredMatch& m : matches) {
    out += (out.empty() ? "" : ";") + m.label + " " + std::to_string(m.truth) + " " + std::to_string(m.pairs_tried);
  }
  return out;
}

Result<std::vector<TruthRecord>> DecodeTruth(const std::string& text) {
  std::vector<TruthRecord> out;
  std::stringstream all(text);
  for (std::string item; std::getline(all, item, ';');) {
    std::istringstream in(item);
    TruthRecord r;
    int flag = 0;
    if (!(in >> r.label >> flag)) return InvalidInput("p04 truth record '" + item + "' is not 'label ignored'");
    r.ignored = flag != 0;
    out.push_back(std::move(r));
  }
  return out;
}

Result<std::vector<ScoredMatch>> DecodeMatches(const std::string& text) {
  std::vector<ScoredMatch> out;
  std::stringstream all(text);
  for (std::string item; std::getline(all, item, ';');) {
    std::istringstream in(item);
    ScoredMatch m;
    if (!(in >> m.label >> m.truth >> m.pairs_tried)) {
      return InvalidInput("p04 match record '" + item + "' is not 'label truth pairs'");
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::string MatchTimeKey(size_t i) {
  char key[32];
  std::snprintf(key, sizeof(key), "match_ms.%03zu", i);
  return key;
}

std::vector<std::string> LibraryObjects(const std::vector<std::string>& objects, const std::string& focus, int size) {
  PB_CHECK(size >= 1 && size <= int(objects.size())) << size;
  PB_CHECK(std::count(objects.begin(), objects.end(), focus) == 1) << focus;
  std::vector<std::string> out = {focus};
  for (const std::string& o : objects) {
    if (int(out.size()) == size) break;
    if (o != focus) out.push_back(o);
  }
  return out;
}

std::vector<Pose> ClipCameraPoses(const Pose& T_world_cam0, const Eigen::Vector3d& pivot, int frames,
                                  double sweep_deg) {
  std::vector<Pose> poses;
  for (int i = 0; i < frames; ++i) {
    const double t = frames > 1 ? double(i) / (frames - 1) - 0.5 : 0.0;
    const double angle = t * sweep_deg * M_PI / 180.0;
    Pose turn = Pose::Identity();
    turn.translate(pivot);
    turn.rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    turn.translate(-pivot);
    poses.push_back(turn * T_world_cam0);
  }
  return poses;
}

std::optional<double> FrameRateAtRecall(const std::vector<double>& rates, const std::vector<double>& recall,
                                        double level) {
  PB_CHECK(rates.size() == recall.size());
  std::optional<double> best;
  for (size_t i = 0; i < rates.size(); ++i) {
    if (!(recall[i] >= level)) continue;
    best = rates[i];
    if (i + 1 < rates.size() && recall[i + 1] < level) {
      const double f = (recall[i] - level) / (recall[i] - recall[i + 1]);
      best = rates[i] + f * (rates[i + 1] - rates[i]);
    }
  }
  return best;
}

std::optional<RatioEstimate> RatioOfMeans(double mean_a, double sd_a, size_t n_a, double mean_b, double sd_b,
                                          size_t n_b) {
  if (!(mean_a > 0 && mean_b > 0) || n_a < 2 || n_b < 2) return std::nullopt;
  // Var(log mean) ~ sd^2 / (n mean^2) (delta method), the two sides independent.
  const double se = std::sqrt(sd_a * sd_a / (n_a * mean_a * mean_a) + sd_b * sd_b / (n_b * mean_b * mean_b));
  const double ratio = mean_a / mean_b;
  return RatioEstimate{ratio, ratio * std::exp(-1.96 * se), ratio * std::exp(1.96 * se)};
}

}  // namespace perceptbench::experiments::p04
