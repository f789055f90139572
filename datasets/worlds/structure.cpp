// Walls, slabs and stairs as planar quads: a wall edge becomes full-height boxes beside its opening,
// a lintel over a door ("door") or a sill and a head around a window ("window"); walls run from the
// floor to the ceiling of their floor and overlap by half a thickness at the corners.
#include <array>

#include "datasets/worlds/layout_internal.h"

namespace perceptbench::worlds::internal {
namespace {

// Box corners by (u, v, z) index bits, and each face's four corners counter-clockwise from outside.
constexpr int kFaces[6][4][3] = {
    {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},  // z-
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // z+
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},  // u-
    {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // u+
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // v-
    {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},  // v+
};

Eigen::Vector3d QuadNormal(const std::array<Eigen::Vector3d, 4>& c) {
  return (c[1] - c[0]).cross(c[2] - c[0]).normalized();
}

void AddSolid(Building* b, const Eigen::AlignedBox3d& box, SurfaceLabel label, int floor) {
  b->solids.push_back({label, floor, box});
  for (Surface& s : BoxQuads(*b, box, label, floor)) b->surfaces.push_back(std::move(s));
}

void AddWallEdge(const WallEdge& e, Building* b) {
  const double t = b->params.wall_thickness_m;
  const double h = b->params.ceiling_height_m;
  const double z0 = b->FloorZ(e.floor);
  // A piece from s0 to s1 along the edge, za to zb above the floor.
  auto piece = [&](double s0, double s1, double za, double zb, SurfaceLabel label) {
    if (s1 - s0 <= 1e-9 || zb - za <= 1e-9) return;
    Eigen::Vector3d lo, hi;
    if (e.along_u) {
      lo = {e.a.x() + s0, e.a.y() - t / 2, z0 + za};
      hi = {e.a.x() + s1, e.a.y() + t / 2, z0 + zb};
    } else {
      lo = {e.a.x() - t / 2, e.a.y() + s0, z0 + za};
      hi = {e.a.x() + t / 2, e.a.y() + s1, z0 + zb};
    }
    AddSolid(b, Eigen::AlignedBox3d(lo, hi), label, e.floor);
  };
  double s = -t / 2;
  for (const Opening& o : e.openings) {
    piece(s, o.s0, 0.0, h, SurfaceLabel::kWall);
    piece(o.s0, o.s1, 0.0, o.z0, o.label);
    piece(o.s0, o.s1, o.z1, h, o.label);
    s = o.s1;
  }
  piece(s, e.Length() + t / 2, 0.0, h, SurfaceLabel::kWall);
}

void AddSlab(const Slab& slab, Building* b) {
  const Room& r = b->rooms[slab.room];
  const double z = b->FloorZ(r.floor) + (slab.ceiling ? b->params.ceiling_height_m : 0.0);
  const Eigen::Vector2d lo = slab.rect.min(), hi = slab.rect.max();
  std::array<Eigen::Vector2d, 4> uv = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
  if (slab.ceiling) std::swap(uv[1], uv[3]);  // faces down
  Surface s;
  s.label = slab.ceiling ? SurfaceLabel::kCeiling : SurfaceLabel::kFloor;
  s.floor = r.floor;
  s.room = r.id;
  for (int i = 0; i < 4; ++i) s.corners[i] = b->Shear(Eigen::Vector3d(uv[i].x(), uv[i].y(), z));
  s.normal = QuadNormal(s.corners);
  b->surfaces.push_back(s);
}

}  // namespace

std::vector<Surface> BoxQuads(const Building& b, const Eigen::AlignedBox3d& box, SurfaceLabel label, int floor) {
  std::vector<Surface> out;
  for (const auto& face : kFaces) {
    Surface s;
    s.label = label;
    s.floor = floor;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d uvz(face[i][0] ? box.max().x() : box.min().x(), face[i][1] ? box.max().y() : box.min().y(),
                                face[i][2] ? box.max().z() : box.min().z());
      s.corners[i] = b.Shear(uvz);
    }
    s.normal = QuadNormal(s.corners);
    out.push_back(s);
  }
  return out;
}

void BuildStructure(const Layout& layout, Building* b) {
  for (const WallEdge& e : layout.edges) AddWallEdge(e, b);
  for (const Slab& s : layout.slabs) AddSlab(s, b);
  for (size_t i = 0; i < layout.steps.size(); ++i) AddSolid(b, layout.steps[i], SurfaceLabel::kStairs, layout.step_floor[i]);
}

}  // namespace perceptbench::worlds::internal
