// The "p04_edgelet_detection" family's experiment keys (p04_detection.h lists them).
#include <algorithm>
#include <map>

#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/families/params_block.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments::p04 {

int PaperViewCount(const std::string& object) {
  static const std::map<std::string, int> kFig5 = {{"parts_box", 72}, {"plier", 111},   {"wood", 73},
                                                   {"driver", 84},    {"wrench", 107},  {"stapler", 79},
                                                   {"e_driver", 53},  {"charger", 46},  {"hammer", 101},
                                                   {"block", 60}};
  auto it = kFig5.find(object);
  return it == kFig5.end() ? 0 : it->second;
}

namespace {

Status ReadObjects(const ConfigNode& root, P04Params* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode objects, root.Child("objects"));
  PB_ASSIGN_OR_RETURN(p->objects, ReadCategories(objects));
  if (p->objects.empty()) return objects.Error("list at least one object");
  std::vector<std::string> sorted = p->objects;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return objects.Error("an object is listed twice");
  if (auto d = root.OptionalChild("distractors")) {
    PB_ASSIGN_OR_RETURN(p->distractors, ReadCategories(*d));
  }
  for (const auto& d : p->distractors) {
    if (std::count(p->objects.begin(), p->objects.end(), d)) {
      return root.Child("distractors").value().Error("'" + d + "' is also an object");
    }
  }
  return Status::Ok();
}

Status ReadTraining(const ConfigNode& root, P04Params* p) {
  p->views.kind = ViewKind::kHemisphere;
  p->views.count = 20;
  // Metres: the middle of the test images' 0.5-1.2 m, so a detector bound to its templates' scale sees the
  // objects at about their training size (a choice; the paper does not give its view distance).
  p->views.radius_m = 0.85;
  auto training = root.OptionalChild("training");
  if (!training) return Status::Ok();
  if (auto v = training->OptionalChild("views")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->views));
  PB_RETURN_IF_ERROR(training->Read("paper_view_counts", &p->paper_view_counts));
  PB_RETURN_IF_ERROR(training->Read("crop_margin_px", &p->crop_margin_px, 0, 64));
  PB_RETURN_IF_ERROR(training->Read("camera_effects", &p->view_camera_effects));
  if (!p->paper_view_counts) return Status::Ok();
  for (const auto& o : p->objects) {
    if (PaperViewCount(o) == 0) {
      return training->Child("paper_view_counts").value().Error("paper p04 Fig. 5 gives no view count for '" + o + "'");
    }
  }
  return Status::Ok();
}

Status ReadRange(const ConfigNode& node, const std::string& key, int lo, int hi, int* min, int* max) {
  auto child = node.OptionalChild(key);
  if (!child) return Status::Ok();
  PB_ASSIGN_OR_RETURN(std::vector<double> v, child->AsDoubleList());
  if (v.size() != 2 || v[0] != int(v[0]) || v[1] != int(v[1]) || v[0] < lo || v[1] > hi || v[0] > v[1]) {
    return child->Error("expected [min, max], integers with " + std::to_string(lo) + " <= min <= max <= " +
                        std::to_string(hi));
  }
  *min = int(v[0]);
  *max = int(v[1]);
  return Status::Ok();
}

// The scene and camera defaults of every p04 image (Fig. 7's test images, the timing family's frames).
void SetSceneDefaults(P04Params* p) {
  // Robot-head cameras at 1.2-1.4 m above the floor, 35-60 degrees down onto the 0.75 m table: 0.5-1.1 m to the
  // target, the paper's 0.5-1.2 m (Sec. IV-A) without cameras beyond it.
  p->scene.camera_height_min_m = 1.2;
  p->scene.camera_height_max_m = 1.4;
  p->scene.camera_tilt_min_deg = 35.0;
  p->scene.camera_tilt_max_deg = 60.0;
  p->scene.upright = true;  // the tools lie in their construction pose (cad_tools.cpp), random yaw
  // Gaussian noise of 2.55 grey levels and a 0.7 px defocus: the "sigma 2-5 grey levels, mild blur" of a
  // Kinect-era RGB camera (notes on p04, Sec. 4), at its low end.
  p->effects.read_noise = 0.01;
  p->effects.defocus_radius_px = 0.7;
}

Status ReadImages(const ConfigNode& root, P04Params* p) {
  SetSceneDefaults(p);
  if (p->distractors.empty()) p->distractors_min = p->distractors_max = 0;
  if (auto images = root.OptionalChild("images")) {
    PB_RETURN_IF_ERROR(images->Read("count", &p->images, 1, 100000));
    PB_RETURN_IF_ERROR(ReadCameraSize(*images, &p->width, &p->height));
    PB_RETURN_IF_ERROR(ReadRange(*images, "targets", 1, 10, &p->targets_min, &p->targets_max));
    PB_RETURN_IF_ERROR(ReadRange(*images, "distractors", 0, 20, &p->distractors_min, &p->distractors_max));
    PB_RETURN_IF_ERROR(images->Read("ignore_visible_below", &p->ignore_visible_below, 0.0, 1.0));
    if (p->targets_max > int(p->objects.size())) {
      return images->Child("targets").value().Error("more targets than objects (" + std::to_string(p->objects.size()) + ")");
    }
    if (p->distractors_max > 0 && p->distractors.empty()) {
      return images->Child("distractors").value().Error("distractors requested but no distractor categories listed");
    }
    if (p->distractors_max > int(p->distractors.size()) * kDistractorVariants) {
      return images->Child("distractors").value().Error(
          "more distractors than distinct models (" + std::to_string(p->distractors.size()) + " categories x " +
          std::to_string(kDistractorVariants) + " variants)");
    }
  }
  p->targets_max = std::min<int>(p->targets_max, int(p->objects.size()));
  p->targets_min = std::min(p->targets_min, p->targets_max);
  PB_RETURN_IF_ERROR(UpdateParamsBlock(root.OptionalChild("scene"), &p->scene));
  return UpdateParamsBlock(root.OptionalChild("camera_effects"), &p->effects);
}

Status ReadEvaluation(const ConfigNode& root, P04Params* p) {
  auto e = root.OptionalChild("evaluation");
  if (!e) return Status::Ok();
  PB_RETURN_IF_ERROR(e->Read("iou_threshold", &p->iou_threshold, 0.01, 1.0));
  PB_RETURN_IF_ERROR(e->Read("fppi_points", &p->fppi_points));
  for (double f : p->fppi_points) {
    if (!(f >= 0 && f <= 1000)) return e->Child("fppi_points").value().Error("each value must be in [0, 1000]");
  }
  PB_RETURN_IF_ERROR(e->Read("canny_low", &p->canny_low, 0.0, 1000.0));
  PB_RETURN_IF_ERROR(e->Read("canny_high", &p->canny_high, p->canny_low, 1000.0));
  if (auto pictures = e->OptionalChild("pictures")) {
    PB_RETURN_IF_ERROR(pictures->Read("images", &p->picture_images, 0, 1000));
    PB_RETURN_IF_ERROR(pictures->Read("detections", &p->picture_detections, 0, 1000));
  }
  PB_RETURN_IF_ERROR(e->Read("recall_stages", &p->recall_stages));
  if (e->OptionalChild("select_at_fppi")) {
    double f = 0;
    PB_RETURN_IF_ERROR(e->Read("select_at_fppi", &f, 0.0, 1000.0));
    if (std::find(p->fppi_points.begin(), p->fppi_points.end(), f) == p->fppi_points.end()) {
      return e->Child("select_at_fppi").value().Error("must be one of fppi_points");
    }
    p->select_at_fppi = f;
  }
  return Status::Ok();
}

}  // namespace

Status ReadP04SceneKeys(const ConfigNode& root, P04Params* p) {
  PB_RETURN_IF_ERROR(ReadObjects(root, p));
  PB_RETURN_IF_ERROR(ReadTraining(root, p));
  SetSceneDefaults(p);
  if (auto images = root.OptionalChild("images")) PB_RETURN_IF_ERROR(ReadCameraSize(*images, &p->width, &p->height));
  PB_RETURN_IF_ERROR(UpdateParamsBlock(root.OptionalChild("scene"), &p->scene));
  return UpdateParamsBlock(root.OptionalChild("camera_effects"), &p->effects);
}

namespace {

// `osd:` instead of the rendered images: the real scenes' keys, and no key of the rendered ones.
Status ReadOsd(const ConfigNode& root, const ConfigNode& osd, P04Params* p) {
  for (const char* key : {"objects", "distractors", "images", "scene", "camera_effects"}) {
    if (root.Has(key)) return root.Child(key).value().Error(std::string("not with osd: (the real scenes set it)"));
  }
  P04OsdData data;
  PB_RETURN_IF_ERROR(ReadP04Osd(osd, &data));
  p->objects = {kOsdObjectLabel};
  p->images = int(data.test.size());
  p->osd = std::move(data);
  if (auto training = root.OptionalChild("training")) {
    PB_RETURN_IF_ERROR(training->Read("crop_margin_px", &p->crop_margin_px, 0, 64));
  }
  PB_RETURN_IF_ERROR(ReadEvaluation(root, p));
  if (p->recall_stages) return root.Child("evaluation").value().Error("recall_stages needs rendered images, not osd:");
  return Status::Ok();
}

}  // namespace

Status ReadP04Params(const ExperimentSpec& spec, const Registries& registries, P04Params* p) {
  const ConfigNode& root = spec.root;
  if (auto osd = root.OptionalChild("osd")) {
    PB_RETURN_IF_ERROR(ReadOsd(root, *osd, p));
  } else {
    PB_RETURN_IF_ERROR(ReadObjects(root, p));
    PB_RETURN_IF_ERROR(ReadTraining(root, p));
    PB_RETURN_IF_ERROR(ReadImages(root, p));
    PB_RETURN_IF_ERROR(ReadEvaluation(root, p));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.detectors_2d, *m, item);
                      }));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
