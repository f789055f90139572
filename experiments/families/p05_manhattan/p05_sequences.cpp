#include "experiments/families/p05_manhattan/p05_sequences.h"

#include "experiments/families/spec_readers.h"

namespace perceptbench::experiments::p05fam {

RenderedSequenceParams P05Sensor::RenderParams(bool truth_images) const {
  RenderedSequenceParams params;
  params.intrinsics = Intrinsics();
  params.kinect_noise = kinect_noise;
  params.kinect.max_range_m = max_range_m;
  params.truth_images = truth_images;
  return params;
}

Status ReadP05Sensor(const ConfigNode& root, P05Sensor* sensor) {
  PB_RETURN_IF_ERROR(root.Read("frame_step", &sensor->frame_step, 1, 1000));
  if (auto camera = root.OptionalChild("camera")) {
    PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &sensor->width, &sensor->height));
  }
  auto noise = root.OptionalChild("noise");
  if (!noise) return Status::Ok();
  std::string model = "kinect";
  PB_RETURN_IF_ERROR(noise->Read("model", &model));
  if (model != "kinect" && model != "none") {
    return noise->Child("model").value().Error("expected kinect or none, got '" + model + "'");
  }
  sensor->kinect_noise = model == "kinect";
  return noise->Read("max_range_m", &sensor->max_range_m, 0.5, 20.0);
}

ProcessedTours::ProcessedTours(const std::vector<odometry::SequenceSpec>& sequences, uint64_t seed, int frame_step) {
  for (const auto& s : sequences) {
    planned.push_back(odometry::EveryNth(odometry::PlanSequence(s, seed).value(), frame_step));
    ids.push_back("sequence=" + s.name);
  }
}

}  // namespace perceptbench::experiments::p05fam
