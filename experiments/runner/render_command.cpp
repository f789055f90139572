// `perceptbench render`: dumps rendered views of one model as PNG (rgb, depth, mask) and organized
// PCD, for looking at what the experiments see.
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/runner/commands.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments {
namespace fs = std::filesystem;

namespace {

// Metres per file unit of --mesh from --units (m, cm, mm, in) or --scale (not both; default 1).
Result<double> MeshScale(const CliOptions& o) {
  if (!o.render_units.empty() && o.render_scale != 0) return InvalidInput("render: give --units or --scale, not both");
  if (o.render_scale != 0) {
    if (!(o.render_scale > 0) || !std::isfinite(o.render_scale)) return InvalidInput("--scale: expected a positive number (metres per file unit)");
    return o.render_scale;
  }
  constexpr std::pair<const char*, double> kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};
  if (o.render_units.empty()) return 1.0;
  for (const auto& [name, scale] : kUnits) {
    if (o.render_units == name) return scale;
  }
  return InvalidInput("--units: expected m, cm, mm or in, got '" + o.render_units + "'");
}

// --mesh read with its units; the load warnings and a suspicious size (mesh_folder.h kSuspiciousExtentM at
// default metres) are printed on stderr.
Result<CadModel> MeshModel(const CliOptions& o) {
  const std::string stem = fs::path(o.render_mesh).stem().string(), id = MapNamesToIds({stem}).front();
  if (id != stem) std::fprintf(stderr, "render: model id '%s' (from the file name '%s')\n", id.c_str(), stem.c_str());
  MeshLoadOptions options;
  PB_ASSIGN_OR_RETURN(options.unit_scale_m, MeshScale(o));
  PB_ASSIGN_OR_RETURN(CadModel model, LoadCadModel(o.render_mesh, id, "mesh", options));
  if (auto w = model.metadata.find("load_warnings"); w != model.metadata.end()) {
    std::fprintf(stderr, "warning: %s: %s\n", o.render_mesh.c_str(), w->second.c_str());
  }
  const double extent = model.mesh->Bounds().sizes().maxCoeff();
  if (o.render_units.empty() && o.render_scale == 0 && extent > kSuspiciousExtentM) {
    std::fprintf(stderr, "warning: %s: largest bounding-box side is %.4g m at the default units (metres); "
                 "pass --units mm (or cm, in) or --scale\n", o.render_mesh.c_str(), extent);
  }
  return model;
}

Result<CadModel> ModelFor(const CliOptions& o) {
  if (!o.render_mesh.empty() && !o.render_model.empty()) return InvalidInput("render: give --model or --mesh, not both");
  if (!o.render_mesh.empty()) return MeshModel(o);
  if (!o.render_units.empty() || o.render_scale != 0) return InvalidInput("render: --units and --scale apply to --mesh");
  if (o.render_model.empty()) return InvalidInput("render: give --model CATEGORY[:VARIANT] or --mesh FILE");
  std::string category = o.render_model;
  int variant = 0;
  if (const auto colon = category.find(':'); colon != std::string::npos) {
    try {
      variant = std::stoi(category.substr(colon + 1));
    } catch (const std::exception&) {
      return InvalidInput("--model: bad variant in '" + o.render_model + "'");
    }
    category = category.substr(0, colon);
  }
  return procedural::MakeCadModel(category, variant, 0);
}

Status WriteViewFiles(const RenderedView& view, const std::string& stem) {
  const int w = view.depth.width, h = view.depth.height;
  // Depth as 16-bit PNG in units of 0.1 mm (BOP's common depth_scale), 0 = no return.
  cv::Mat depth(h, w, CV_16UC1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::min(65535.0, std::round(view.depth.at(u, v) * 1e4)));
    }
  }
  if (!cv::imwrite(stem + "_depth.png", depth)) return IoError(stem + "_depth.png: cannot write");
  if (!view.rgb.empty()) {
    cv::Mat rgb(h, w, CV_8UC3, const_cast<uint8_t*>(view.rgb.data.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    if (!cv::imwrite(stem + "_rgb.png", bgr)) return IoError(stem + "_rgb.png: cannot write");
  }
  if (!view.mask.empty()) {
    cv::Mat mask(h, w, CV_16UC1, const_cast<uint16_t*>(view.mask.data.data()));
    if (!cv::imwrite(stem + "_mask.png", mask)) return IoError(stem + "_mask.png: cannot write");
  }
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  ToOrganizedCloud(view, &cloud);
  if (pcl::io::savePCDFileBinary(stem + ".pcd", cloud) != 0) return IoError(stem + ".pcd: cannot write");
  return Status::Ok();
}

// Renders and writes every view; stops early (setting *interrupted) when o.stop is set.
Status Render(const CliOptions& o, bool* interrupted) {
  if (o.render_out.empty()) return InvalidInput("--out: empty path (name an output folder, e.g. render_out)");
  PB_ASSIGN_OR_RETURN(CadModel model, ModelFor(o));
  ViewSamplingParams views;
  PB_ASSIGN_OR_RETURN(views.kind, ParseViewKind(o.render_views));
  views.subdivision_level = o.render_level;
  views.count = o.render_count;
  views.radius_m = o.render_radius_m;
  PB_RETURN_IF_ERROR(views.Validate().WithContext("render"));
  if (o.render_noise != "none" && o.render_noise != "kinect") return InvalidInput("--noise: expected none or kinect");
  if (o.render_width < 8 || o.render_height < 8) return InvalidInput("--width/--height: at least 8 pixels");
  PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(views));
  PB_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, CreateOsmesaRenderer());
  PB_ASSIGN_OR_RETURN(MeshHandle handle, renderer->Upload(*model.mesh));
  const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(o.render_width, o.render_height);
  std::error_code ec;
  fs::create_directories(o.render_out, ec);
  if (ec) return IoError(o.render_out + ": cannot create: " + ec.message());
  RenderOptions options;
  options.normals = o.render_noise == "kinect";  // the noise model uses incidence angles
  for (size_t i = 0; i < poses.size(); ++i) {
    if (o.stop != nullptr && o.stop->load()) {
      *interrupted = true;
      std::fprintf(stderr, "render: interrupted after %zu of %zu views -> %s\n", i, poses.size(), o.render_out.c_str());
      return Status::Ok();
    }
    PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(intrinsics, poses[i], {RenderItem{handle, Pose::Identity(), 1}}, options));
    if (o.render_noise == "kinect") {
      PB_ASSIGN_OR_RETURN(view, ApplyKinectNoise(view, KinectNoiseParams{}, i));
    }
    char view_suffix[32];
    std::snprintf(view_suffix, sizeof(view_suffix), "_view%03zu", i);
    PB_RETURN_IF_ERROR(WriteViewFiles(view, (fs::path(o.render_out) / (model.id + view_suffix)).string()));
  }
  std::fprintf(stderr, "render: %zu views of %s (%s) -> %s\n", poses.size(), model.id.c_str(),
               renderer->Description().c_str(), o.render_out.c_str());
  return Status::Ok();
}

}  // namespace

int CommandRender(const CliOptions& o) {
  bool interrupted = false;
  const Status s = Render(o, &interrupted);
  if (s.ok()) return interrupted ? 130 : 0;
  std::cerr << "error: " << s.message() << "\n";
  return (s.code() == StatusCode::kInvalidInput || s.code() == StatusCode::kNotFound) ? 2 : 1;
}

}  // namespace perceptbench::experiments
