// The visible-surface discrepancy of a recognition (tabletop_family.h VsdError): the model rendered
// alone at the estimated and at the true pose, compared on the scene's own (noisy) depth by BOP's VSD.
#include "experiments/evaluators/vsd.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"

namespace perceptbench::experiments::p01 {
namespace {

/// Depth of `m` alone at T_cam_obj, with the draw's intrinsics.
Result<DepthImage> ModelDepth(const PreparedModel& m, const Pose& T_cam_obj, const SceneDraw& draw,
                              WorkerContext& context) {
  PB_ASSIGN_OR_RETURN(const MeshHandle mesh, context.UploadOnce(m.model.id, *m.model.mesh));
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(draw.view.intrinsics, T_cam_obj.inverse(),
                                                          {RenderItem{mesh, Pose::Identity(), 1}}, options));
  return std::move(view.depth);
}

}  // namespace

Result<double> VsdError(const PreparedModel& m, const Pose& T_est, const Pose& T_true, const SceneDraw& draw,
                        const TabletopParams& p, WorkerContext& context) {
  PB_ASSIGN_OR_RETURN(const DepthImage est, ModelDepth(m, T_est, draw, context));
  PB_ASSIGN_OR_RETURN(const DepthImage gt, ModelDepth(m, T_true, draw, context));
  evaluators::VsdParams params;
  params.delta_m = p.vsd_delta_m;
  params.taus = {p.vsd_tau_m};
  params.normalized_by_diameter = false;
  params.cost = evaluators::VsdCost::kStep;
  PB_ASSIGN_OR_RETURN(const std::vector<double> e,
                      evaluators::Vsd(draw.view.depth, est, gt, draw.view.intrinsics, m.diameter, params));
  return e.front();
}

}  // namespace perceptbench::experiments::p01
