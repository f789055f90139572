#include "experiments/evaluators/detection_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Status CheckBox(const Box2d& b, const std::string& what) {
  for (double v : {b.x_min, b.y_min, b.x_max, b.y_max}) {
    if (!std::isfinite(v)) return InvalidInput(what + ": a coordinate is not finite");
  }
  if (b.x_max < b.x_min || b.y_max < b.y_min) return InvalidInput(what + ": x_max < x_min or y_max < y_min");
  return Status::Ok();
}

Status CheckIouThreshold(const std::string& function, double iou_threshold) {
  if (!(iou_threshold > 0 && iou_threshold <= 1)) {
    return InvalidInput(function + ": iou_threshold must be in (0, 1] (got " + std::to_string(iou_threshold) + ")");
  }
  return Status::Ok();
}

// One class's boxes: indices into the inputs, in input order.
struct ClassBoxes {
  std::vector<const GroundTruthBox*> truth;
  std::vector<const DetectionBox*> detections;
};

Result<std::map<std::string, ClassBoxes>> GroupByClass(const std::vector<GroundTruthBox>& truth,
                                                       const std::vector<DetectionBox>& detections) {
  std::map<std::string, ClassBoxes> classes;
  for (size_t i = 0; i < truth.size(); ++i) {
    PB_RETURN_IF_ERROR(CheckBox(truth[i].box, "ground-truth box " + std::to_string(i)));
    classes[truth[i].label].truth.push_back(&truth[i]);
  }
  for (size_t i = 0; i < detections.size(); ++i) {
    PB_RETURN_IF_ERROR(CheckBox(detections[i].box, "detection " + std::to_string(i)));
    if (!std::isfinite(detections[i].score)) {
      return InvalidInput("detection " + std::to_string(i) + ": score not finite");
    }
    classes[detections[i].label].detections.push_back(&detections[i]);
  }
  return classes;
}

// Decreasing score; equal scores keep input order (MATLAB's sort and numpy's mergesort are stable).
void SortByScore(std::vector<const DetectionBox*>* detections) {
  std::stable_sort(detections->begin(), detections->end(),
                   [](const DetectionBox* a, const DetectionBox* b) { return a->score > b->score; });
}

// VOCevaldet.m's matching for one class: the detections in decreasing score order with their outcomes.
ClassMatches VocMatchClass(const std::string& label, ClassBoxes boxes, double iou_threshold) {
  ClassMatches out;
  out.label = label;
  for (const GroundTruthBox* g : boxes.truth) out.num_positive += g->ignore ? 0 : 1;
  SortByScore(&boxes.detections);
  std::vector<bool> taken(boxes.truth.size(), false);
  for (const DetectionBox* d : boxes.detections) {
    double best = -1.0;
    int best_g = -1;
    for (size_t g = 0; g < boxes.truth.size(); ++g) {
      if (boxes.truth[g]->image != d->image) continue;
      const double iou = IntersectionOverUnion(d->box, boxes.truth[g]->box);
      if (iou > best) best = iou, best_g = static_cast<int>(g);
    }
    MatchOutcome outcome = MatchOutcome::kFalsePositive;
    if (best_g >= 0 && best >= iou_threshold) {
      if (boxes.truth[best_g]->ignore) {
        outcome = MatchOutcome::kIgnored;
      } else if (!taken[best_g]) {
        taken[best_g] = true;
        outcome = MatchOutcome::kTruePositive;
      }
    }
    out.matches.push_back({d->score, d->image, outcome});
  }
  return out;
}

// VOCevaldet.m's matching and VOCap.m's all-point AP for one class.
ClassAveragePrecision VocClass(const std::string& label, ClassBoxes boxes, double iou_threshold) {
  ClassAveragePrecision out;
  out.label = label;
  out.num_detections = boxes.detections.size();
  const ClassMatches matches = VocMatchClass(label, std::move(boxes), iou_threshold);
  out.num_positive = matches.num_positive;
  double tp = 0, fp = 0;
  for (const ScoredMatch& m : matches.matches) {
    if (m.outcome == MatchOutcome::kTruePositive) ++tp;
    if (m.outcome == MatchOutcome::kFalsePositive) ++fp;
    out.precision.push_back(tp + fp > 0 ? tp / (tp + fp) : 0.0);
    out.recall.push_back(out.num_positive > 0 ? tp / static_cast<double>(out.num_positive) : kNaN);
  }
  if (out.num_positive == 0) {
    out.undefined = true;
    out.average_precision = kNaN;
    return out;
  }
  // mrec = [0, rec, 1], mpre = [0, prec, 0]; mpre made non-increasing from the right; AP sums
  // (mrec[i+1] - mrec[i]) mpre[i+1] where recall changes.
  std::vector<double> mrec{0.0}, mpre{0.0};
  mrec.insert(mrec.end(), out.recall.begin(), out.recall.end());
  mpre.insert(mpre.end(), out.precision.begin(), out.precision.end());
  mrec.push_back(1.0);
  mpre.push_back(0.0);
  for (size_t i = mpre.size() - 1; i-- > 0;) mpre[i] = std::max(mpre[i], mpre[i + 1]);
  double ap = 0.0;
  for (size_t i = 0; i + 1 < mrec.size(); ++i) {
    if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
  }
  out.average_precision = ap;
  return out;
}

// One detection after COCO matching at one threshold.
struct CocoMatch {
  double score;
  bool matched, ignored;
};

// pycocotools evaluateImg for one image, class and threshold: `truth` has non-ignored boxes first,
// `detections` are sorted and truncated.
void CocoMatchImage(const std::vector<const GroundTruthBox*>& truth, const std::vector<const DetectionBox*>& detections,
                    double t, std::vector<CocoMatch>* out) {
  std::vector<bool> taken(truth.size(), false);
  for (const DetectionBox* d : detections) {
    double iou = std::min(t, 1.0 - 1e-10);
    int m = -1;
    for (size_t g = 0; g < truth.size(); ++g) {
      if (taken[g]) continue;
      if (m > -1 && !truth[m]->ignore && truth[g]->ignore) break;
      const double overlap = IntersectionOverUnion(d->box, truth[g]->box);
      if (overlap < iou) continue;
      iou = overlap;
      m = static_cast<int>(g);
    }
    if (m >= 0) taken[m] = true;
    out->push_back(CocoMatch{d->score, m >= 0, m >= 0 && truth[m]->ignore});
  }
}

// pycocotools accumulate for one class and threshold: AP over the 101 recall thresholds.
double CocoAp(std::vector<CocoMatch> matches, size_t num_positive) {
  std::stable_sort(matches.begin(), matches.end(),
                   [](const CocoMatch& a, const CocoMatch& b) { return a.score > b.score; });
  const size_t n = matches.size();
  std::vector<double> recall(n), precision(n);
  double tp = 0, fp = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!matches[i].ignored) (matches[i].matched ? tp : fp) += 1;
    recall[i] = tp / static_cast<double>(num_positive);
    precision[i] = tp / (tp + fp + std::numeric_limits<double>::epsilon());  // np.spacing(1)
  }
  for (size_t i = n; i-- > 1;) precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double sum = 0.0;
  for (int r = 0; r <= 100; ++r) {
    const double threshold = r == 100 ? 1.0 : r * (1.0 / 100);  // np.linspace(0, 1, 101)
    const size_t idx = static_cast<size_t>(std::lower_bound(recall.begin(), recall.end(), threshold) - recall.begin());
    if (idx < n) sum += precision[idx];
  }
  return sum / 101.0;
}

// Per-threshold AP of one class (10 values), or empty when the class has no non-ignored box.
std::vector<double> CocoClass(const ClassBoxes& boxes, int max_detections) {
  std::map<int, ClassBoxes> images;  // by image id, increasing (pycocotools sorts imgIds)
  size_t num_positive = 0;
  for (const GroundTruthBox* g : boxes.truth) {
    images[g->image].truth.push_back(g);
    num_positive += g->ignore ? 0 : 1;
  }
  if (num_positive == 0) return {};
  for (const DetectionBox* d : boxes.detections) images[d->image].detections.push_back(d);
  for (auto& [id, image] : images) {
    std::stable_sort(image.truth.begin(), image.truth.end(),
                     [](const GroundTruthBox* a, const GroundTruthBox* b) { return !a->ignore && b->ignore; });
    SortByScore(&image.detections);
    if (image.detections.size() > static_cast<size_t>(max_detections)) image.detections.resize(max_detections);
  }
  std::vector<double> ap;
  const double step = (0.95 - 0.5) / 9;  // np.linspace(0.5, 0.95, 10)
  for (int i = 0; i < 10; ++i) {
    const double t = i == 9 ? 0.95 : i * step + 0.5;
    std::vector<CocoMatch> matches;
    for (const auto& [id, image] : images) CocoMatchImage(image.truth, image.detections, t, &matches);
    ap.push_back(CocoAp(std::move(matches), num_positive));
  }
  return ap;
}

}  // namespace

double IntersectionOverUnion(const Box2d& a, const Box2d& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  const double inter = (w > 0 && h > 0) ? w * h : 0.0;
  const double uni = (a.x_max - a.x_min) * (a.y_max - a.y_min) + (b.x_max - b.x_min) * (b.y_max - b.y_min) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

Result<std::vector<ClassMatches>> VocMatches(const std::vector<GroundTruthBox>& truth,
                                             const std::vector<DetectionBox>& detections, double iou_threshold) {
  PB_RETURN_IF_ERROR(CheckIouThreshold("VocMatches", iou_threshold));
  PB_ASSIGN_OR_RETURN(auto classes, GroupByClass(truth, detections));
  std::vector<ClassMatches> out;
  for (auto& [label, boxes] : classes) out.push_back(VocMatchClass(label, std::move(boxes), iou_threshold));
  return out;
}

Result<DetectionSummary> VocAveragePrecision(const std::vector<GroundTruthBox>& truth,
                                             const std::vector<DetectionBox>& detections, double iou_threshold) {
  PB_RETURN_IF_ERROR(CheckIouThreshold("VocAveragePrecision", iou_threshold));
  PB_ASSIGN_OR_RETURN(auto classes, GroupByClass(truth, detections));
  DetectionSummary summary;
  double sum = 0;
  int defined = 0;
  for (auto& [label, boxes] : classes) {
    summary.per_class.push_back(VocClass(label, std::move(boxes), iou_threshold));
    if (!summary.per_class.back().undefined) sum += summary.per_class.back().average_precision, ++defined;
  }
  summary.mean_ap = defined > 0 ? sum / defined : kNaN;
  return summary;
}

Result<CocoSummary> CocoAveragePrecision(const std::vector<GroundTruthBox>& truth,
                                         const std::vector<DetectionBox>& detections, int max_detections) {
  if (max_detections < 1) {
    return InvalidInput("CocoAveragePrecision: max_detections must be >= 1 (got " + std::to_string(max_detections) +
                        ")");
  }
  PB_ASSIGN_OR_RETURN(auto classes, GroupByClass(truth, detections));
  CocoSummary summary;
  double sum = 0, sum50 = 0, sum75 = 0;
  int defined = 0;
  for (const auto& [label, boxes] : classes) {
    const std::vector<double> ap = CocoClass(boxes, max_detections);
    if (ap.empty()) {
      summary.per_class.emplace_back(label, kNaN);
      continue;
    }
    const double mean = std::accumulate(ap.begin(), ap.end(), 0.0) / ap.size();
    summary.per_class.emplace_back(label, mean);
    sum += mean, sum50 += ap[0], sum75 += ap[5], ++defined;
  }
  summary.ap = defined > 0 ? sum / defined : kNaN;
  summary.ap50 = defined > 0 ? sum50 / defined : kNaN;
  summary.ap75 = defined > 0 ? sum75 / defined : kNaN;
  return summary;
}

}  // namespace perceptbench::evaluators
