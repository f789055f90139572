// The "p04_edgelet_timing" family's experiment keys (p04_timing_family.h lists them).
#include <algorithm>
#include <cmath>

#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/families/p04_edgelets/p04_timing_rows.h"
#include "methods/p04_edgelets/p04_edgelets.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p04 {
namespace {

// Whole numbers in [lo, hi], each once, ascending.
Status ReadSizes(const ConfigNode& block, const std::string& key, int lo, int hi, std::vector<int>* out) {
  PB_ASSIGN_OR_RETURN(ConfigNode node, block.Child(key));
  PB_ASSIGN_OR_RETURN(std::vector<double> v, node.AsDoubleList());
  out->clear();
  for (double x : v) {
    if (x != std::floor(x) || x < lo || x > hi || (!out->empty() && x <= out->back())) {
      return node.Error("expected ascending whole numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    out->push_back(int(x));
  }
  if (out->empty()) return node.Error("list at least one value");
  return Status::Ok();
}

Status ReadFirstDetection(const ConfigNode& root, P04TimingParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode block, root.Child("first_detection"));
  PB_ASSIGN_OR_RETURN(ConfigNode targets, block.Child("targets"));
  PB_RETURN_IF_ERROR(block.Read("targets", &p->targets));
  if (p->targets.empty()) return targets.Error("list at least one target");
  for (const std::string& t : p->targets) {
    if (std::count(p->objects.begin(), p->objects.end(), t) != 1)
      return targets.Error("'" + t + "' is not one of objects");
    if (std::count(p->targets.begin(), p->targets.end(), t) != 1) return targets.Error("'" + t + "' is listed twice");
  }
  PB_RETURN_IF_ERROR(ReadSizes(block, "library_sizes", 1, int(p->objects.size()), &p->library_sizes));
  return block.Read("seeds", &p->seeds, 1, 100000);
}

Status ReadBudget(const ConfigNode& root, P04TimingParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode block, root.Child("budget"));
  PB_ASSIGN_OR_RETURN(ConfigNode rates, block.Child("frame_rates"));
  PB_ASSIGN_OR_RETURN(p->frame_rates, rates.AsDoubleList());
  if (p->frame_rates.empty()) return rates.Error("list at least one frame rate");
  for (size_t i = 0; i < p->frame_rates.size(); ++i) {
    if (!(p->frame_rates[i] > 0 && p->frame_rates[i] <= 1000) ||
        (i > 0 && p->frame_rates[i] <= p->frame_rates[i - 1])) {
      return rates.Error("expected ascending frame rates in (0, 1000] per second");
    }
  }
  PB_RETURN_IF_ERROR(block.Read("frames", &p->frames, 1, 100000));
  PB_RETURN_IF_ERROR(block.Read("seeds", &p->seeds, 1, 100000));
  if (auto clip = block.OptionalChild("clip")) {
    PB_RETURN_IF_ERROR(clip->Read("objects", &p->clip_objects, 1, int(p->objects.size())));
    PB_RETURN_IF_ERROR(clip->Read("distractors", &p->clip_distractors, 0, 20));
    PB_RETURN_IF_ERROR(clip->Read("sweep_deg", &p->sweep_deg, 0.0, 360.0));
    PB_RETURN_IF_ERROR(clip->Read("add_distractors", &p->add_distractors));
    if (auto per = clip->OptionalChild("per_object")) {
      PB_RETURN_IF_ERROR(clip->Read("per_object", &p->clip_targets));
      for (const std::string& t : p->clip_targets) {
        if (std::count(p->objects.begin(), p->objects.end(), t) != 1) return per->Error("'" + t + "' is not one of objects");
        if (std::count(p->clip_targets.begin(), p->clip_targets.end(), t) != 1) return per->Error("'" + t + "' is listed twice");
      }
      if (p->clip_targets.empty()) return per->Error("list at least one object");
    }
    if (p->clip_distractors > 0 && p->distractors.empty()) {
      return clip->Child("distractors").value().Error("distractors requested but no distractor categories listed");
    }
  }
  p->clip_objects = std::min<int>(p->clip_objects, int(p->objects.size()));
  p->clip_distractors = p->distractors.empty() ? 0 : p->clip_distractors;
  PB_RETURN_IF_ERROR(ReadSizes(block, "library_sizes", 1, int(p->objects.size()), &p->library_sizes));
  auto claims = block.OptionalChild("recall_claims");
  if (!claims) return Status::Ok();
  PB_ASSIGN_OR_RETURN(std::vector<ConfigNode> items, claims->Elements());
  for (const ConfigNode& item : items) {
    P04TimingParams::RecallClaim c;
    PB_RETURN_IF_ERROR(item.Read("library_size", &c.library_size, 1, int(p->objects.size())));
    PB_RETURN_IF_ERROR(item.Read("frame_rate", &c.frame_rate, 0.0, 1000.0));
    if (!std::count(p->library_sizes.begin(), p->library_sizes.end(), c.library_size)) {
      return item.Error("library_size " + std::to_string(c.library_size) + " is not one of library_sizes");
    }
    if (!std::count(p->frame_rates.begin(), p->frame_rates.end(), c.frame_rate)) {
      return item.Error("frame_rate is not one of frame_rates");
    }
    p->recall_claims.push_back(c);
  }
  return Status::Ok();
}

}  // namespace

Status ReadP04TimingParams(const ExperimentSpec& spec, const Registries& registries, P04TimingParams* p) {
  const ConfigNode& root = spec.root;
  P04Params shared;
  PB_RETURN_IF_ERROR(ReadP04SceneKeys(root, &shared));
  p->objects = shared.objects, p->distractors = shared.distractors;
  p->training = {shared.views, shared.paper_view_counts, shared.crop_margin_px};
  p->width = shared.width, p->height = shared.height;
  p->scene = shared.scene, p->effects = shared.effects;
  PB_ASSIGN_OR_RETURN(ConfigNode mode, root.Child("mode"));
  PB_ASSIGN_OR_RETURN(std::string m, mode.AsString());
  if (m == "first_detection") {
    p->mode = TimingMode::kFirstDetection;
    PB_RETURN_IF_ERROR(ReadFirstDetection(root, p));
  } else if (m == "budget") {
    p->mode = TimingMode::kBudget;
    PB_RETURN_IF_ERROR(ReadBudget(root, p));
  } else {
    return mode.Error("expected first_detection or budget, got '" + m + "'");
  }
  if (auto e = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(e->Read("iou_threshold", &p->iou_threshold, 0.01, 1.0));
    PB_RETURN_IF_ERROR(e->Read("recall_level", &p->recall_level, 0.0, 1.0));
    PB_RETURN_IF_ERROR(e->Read("ignore_visible_below", &p->ignore_visible_below, 0.0, 1.0));
    PB_RETURN_IF_ERROR(e->Read("gap_within_frames", &p->gap_within_frames, 1, 1000));
    PB_RETURN_IF_ERROR(e->Read("canny_low", &p->canny_low, 0.0, 1000.0));
    PB_RETURN_IF_ERROR(e->Read("canny_high", &p->canny_high, p->canny_low, 1000.0));
    PB_RETURN_IF_ERROR(e->Read("clutter_claim_low", &p->clutter_claim_low, 0.0, 1.0));
    PB_RETURN_IF_ERROR(e->Read("clutter_claim_high", &p->clutter_claim_high, p->clutter_claim_low, 1.0));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(
      std::vector<MethodSpec> specs, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* s) {
        if (s->name != ::perceptbench::p04::EdgeletDetector::kName) {
          return item.Error(std::string("the timing protocols search with ") +
                            ::perceptbench::p04::EdgeletDetector::kName + " only, got '" + s->name + "'");
        }
        return CheckCreatable(registries.detectors_2d, *s, item);
      }));
  if (specs.size() != 1) return methods.Error("list exactly one method (p04_edgelets)");
  p->method = specs[0];
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
