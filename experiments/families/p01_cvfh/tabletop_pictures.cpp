// The pictures of "p01_tabletop_recognition" trials and their gallery (tabletop_family.h
// WriteRecognitionPicture, AddRecognitionGallery), drawn with experiments/families/kit/overlay_picture.h.
#include <map>
#include <string>
#include <utility>

#include "experiments/families/kit/overlay_picture.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"

namespace perceptbench::experiments::p01 {
namespace {

// Drawing choices (not from the paper): the estimate's silhouette tinted at 35 % so the scene stays
// visible under it, outlines 2 px wide inside the silhouette so the colour reads in a 200 px thumbnail.
constexpr double kTintAlpha = 0.35;
constexpr int kOutlinePx = 2;

const PreparedModel* FindPrepared(const std::vector<PreparedModel>& models, const std::string& id) {
  for (const PreparedModel& m : models) {
    if (m.model.id == id) return &m;
  }
  return nullptr;
}

}  // namespace

Result<std::string> WriteRecognitionPicture(const std::string& method_label, const std::vector<DrawnEstimate>& drawn,
                                            const SceneDraw& draw, const TrialInputs& in, WorkerContext& context) {
  RgbImage picture = kit::ScenePicture(draw.view.rgb, draw.view.depth);
  for (const DrawnEstimate& e : drawn) {
    const PreparedModel* model = e.has_estimate ? FindPrepared(*in.models, e.model_id) : nullptr;
    if (model == nullptr) {
      // No estimate: the object's own (sensor) mask, outlined as missed.
      const uint16_t id = draw.scene.objects[e.k].instance_id;
      if (!draw.view.mask.empty()) kit::OutlineRegion(draw.view.mask, id, kit::kMissedColour, kOutlinePx, &picture);
      continue;
    }
    PB_ASSIGN_OR_RETURN(const MaskImage mask, kit::RenderModelMask(context, model->model.id, *model->model.mesh,
                                                                    draw.view.intrinsics, e.T_cam_obj));
    const kit::Rgb colour = e.correct ? kit::kCorrectColour : kit::kWrongColour;
    kit::TintRegion(mask, 1, colour, kTintAlpha, &picture);
    kit::OutlineRegion(mask, 1, colour, kOutlinePx, &picture);
  }
  return kit::WritePicture(context, kit::IdSlug(method_label), picture);
}

void AddRecognitionGallery(const std::vector<reports::ResultRow>& rows, reports::ExperimentReport* report) {
  const TabletopRows& f = Rows();
  struct Tally {
    reports::GalleryItem item;
    int objects = 0, correct = 0, visual = 0;
  };
  std::vector<Tally> tallies;
  std::map<std::string, size_t> index;  // picture path -> tallies entry, in first-row order
  for (const reports::ResultRow& r : rows) {
    const std::string& path = f.picture.Get(r);
    if (r.status != reports::RowStatus::kOk || path.empty()) continue;
    auto [it, fresh] = index.emplace(path, tallies.size());
    if (fresh) {
      tallies.emplace_back();
      tallies.back().item.title = f.scene.Get(r) + ", " + r.method;
      tallies.back().item.picture = path;
      tallies.back().item.thumbnail = kit::ThumbnailPath(path);
    }
    Tally& t = tallies[it->second];
    ++t.objects;
    t.correct += f.correct.Get(r).value_or(0.0) == 1.0;
    t.visual += f.visual_correct.Get(r).value_or(0.0) == 1.0;
  }
  if (tallies.empty()) return;
  reports::Gallery g;
  g.id = "recognition";
  g.title = "Scenes with the estimates drawn over them";
  g.order = "worst first: most scored objects not recognised correctly (rows with correct = 0), ties in plan order";
  g.legend = "Green: the best hypothesis's model drawn at its estimated pose, judged correct (right model, MSSD <= "
             "the correct fraction of the diameter); red: judged wrong (wrong model or pose); yellow outline: an object "
             "without an estimate (not segmented, or no hypothesis).";
  for (Tally& t : tallies) {
    t.item.badness = t.objects - t.correct;
    t.item.caption = std::to_string(t.correct) + " of " + std::to_string(t.objects) + " objects correct, " +
                     std::to_string(t.visual) + " visually correct";
    g.items.push_back(std::move(t.item));
  }
  report->galleries.push_back(std::move(g));
}

}  // namespace perceptbench::experiments::p01
