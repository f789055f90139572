#include "datasets/lod/lod_chain.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace perceptbench::lod {
namespace {

// The mesh with vertices welded by exact position and triangles that welding degenerates dropped.
vtkSmartPointer<vtkPolyData> WeldedPolyData(const Mesh& mesh) {
  std::map<std::array<float, 3>, vtkIdType> index;
  std::vector<vtkIdType> remap(mesh.vertices.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f& v = mesh.vertices[i];
    const auto [it, inserted] = index.emplace(std::array<float, 3>{v.x(), v.y(), v.z()}, points->GetNumberOfPoints());
    if (inserted) points->InsertNextPoint(v.x(), v.y(), v.z());
    remap[i] = it->second;
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const vtkIdType ids[3] = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) continue;
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

Mesh FromPolyData(vtkPolyData* poly) {
  Mesh mesh;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    mesh.vertices.emplace_back(float(p[0]), float(p[1]), float(p[2]));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c) {
    poly->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 3) continue;
    mesh.triangles.emplace_back(int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2)));
  }
  return mesh;
}

// Largest distance from a vertex of `from` to the triangles of `to`.
double OneSidedVertexDeviation(const Mesh& from, const Mesh& to) {
  vtkSmartPointer<vtkPolyData> surface = WeldedPolyData(to);
  if (surface->GetNumberOfCells() == 0) return from.vertices.empty() ? 0.0 : INFINITY;
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  double worst2 = 0.0;
  for (const Eigen::Vector3f& v : from.vertices) {
    const double x[3] = {v.x(), v.y(), v.z()};
    double closest[3], dist2 = 0.0;
    vtkIdType cell = -1;
    int sub = -1;
    locator->FindClosestPoint(x, closest, cell, sub, dist2);
    worst2 = std::max(worst2, dist2);
  }
  return std::sqrt(worst2);
}

}  // namespace

Result<Mesh> DecimateQuadric(const Mesh& mesh, double target_reduction) {
  if (!(target_reduction >= 0.0 && target_reduction < 1.0)) {
    return InvalidInput("DecimateQuadric: target_reduction " + std::to_string(target_reduction) +
                        " outside [0, 1)");
  }
  if (mesh.triangles.empty()) return InvalidInput("DecimateQuadric: mesh has no triangles");
  vtkSmartPointer<vtkPolyData> input = WeldedPolyData(mesh);
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(input);
  decimate->SetTargetReduction(target_reduction);
  decimate->VolumePreservationOn();  // keeps the solid's volume (less normal drift; VTK docs)
  decimate->Update();
  Mesh out = FromPolyData(decimate->GetOutput());
  if (out.triangles.empty()) {
    return InvalidInput("DecimateQuadric: no triangles left at target_reduction " + std::to_string(target_reduction));
  }
  out.ComputeVertexNormals();
  return out;
}

double VertexDeviation(const Mesh& a, const Mesh& b) {
  return std::max(OneSidedVertexDeviation(a, b), OneSidedVertexDeviation(b, a));
}

Status LodParams::Validate() const {
  for (size_t i = 0; i < reductions.size(); ++i) {
    const double r = reductions[i];
    if (!(r > 0.0 && r < 1.0) || (i > 0 && !(r > reductions[i - 1]))) {
      return InvalidInput("LodParams.reductions[" + std::to_string(i) + "] = " + std::to_string(r) +
                          ": each must be in (0, 1) and above the previous one");
    }
  }
  return Status::Ok();
}

Result<LodChain> BuildLodChain(const Mesh& mesh, const LodParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  PB_RETURN_IF_ERROR(mesh.Validate().WithContext("BuildLodChain"));
  LodChain chain;
  const Eigen::AlignedBox3f box = mesh.Bounds();
  chain.centre = box.center().cast<double>();
  chain.radius_m = 0.5 * double(box.diagonal().norm());
  chain.levels.push_back(mesh);
  chain.deviation_m.push_back(0.0);
  for (double reduction : params.reductions) {
    Result<Mesh> level = DecimateQuadric(mesh, reduction);
    if (!level.ok() || level->triangles.size() >= chain.levels.back().triangles.size()) break;
    chain.deviation_m.push_back(VertexDeviation(*level, mesh));
    chain.levels.push_back(std::move(level).value());
  }
  return chain;
}

int PickLodLevel(const LodChain& chain, const CameraIntrinsics& k, const Pose& T_cam_obj, double max_error_px) {
  constexpr double kMinDistanceM = 0.01;
  const double z = (T_cam_obj * chain.centre).z() - chain.radius_m;
  if (!(z >= kMinDistanceM)) return 0;
  const double focal = std::max(k.fx, k.fy);
  int best = 0;
  for (int i = 1; i < int(chain.levels.size()); ++i) {
    if (focal * chain.deviation_m[i] / z <= max_error_px) best = i;
  }
  return best;
}

}  // namespace perceptbench::lod
