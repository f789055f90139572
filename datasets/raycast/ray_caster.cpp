#include "datasets/raycast/ray_caster.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace perceptbench {
namespace {

constexpr int kLeafSize = 4;      // a node with this many triangles or fewer becomes a leaf
constexpr int kMaxLeafSize = 32;  // SAH may keep up to this many in a leaf when no split pays off
constexpr int kNumBins = 16;      // SAH bins per axis (binned SAH, Wald 2007)
constexpr int kMaxDepth = 60;     // hard cap; the traversal stack below is sized for it
constexpr int kStackSize = kMaxDepth + 8;
constexpr double kTraversalCost = 1.0;  // SAH cost of visiting a node, relative to one triangle test
// Barycentric tolerance: a ray through a shared edge hits at least one of the two triangles despite
// rounding (the hit point is then at most ~1e-12 relative off the triangle, far below any tolerance).
constexpr double kBaryEps = 1e-12;

double HalfArea(const Eigen::AlignedBox3d& b) {
  if (b.isEmpty()) return 0.0;
  const Eigen::Vector3d e = b.sizes();
  return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
}

// Slab test; inv = 1 / d per component (finite: zero components were replaced by a tiny value).
inline bool HitBox(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& inv,
                   double t_min, double t_max, double* t_enter) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (b.min()[a] - o[a]) * inv[a];
    double t1 = (b.max()[a] - o[a]) * inv[a];
    if (t0 > t1) std::swap(t0, t1);
    t_min = t0 > t_min ? t0 : t_min;
    t_max = t1 < t_max ? t1 : t_max;
    if (t_min > t_max) return false;
  }
  *t_enter = t_min;
  return true;
}

}  // namespace

Result<RayCaster> RayCaster::Build(const std::vector<std::pair<const Mesh*, Pose>>& items,
                                   const std::vector<uint16_t>& instance_ids) {
  if (items.size() != instance_ids.size()) {
    return InvalidInput("RayCaster::Build: " + std::to_string(items.size()) + " items but " +
                        std::to_string(instance_ids.size()) + " instance_ids");
  }
  RayCaster rc;
  rc.num_items_ = items.size();
  rc.item_instance_ids_ = instance_ids;
  size_t total = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string where = "RayCaster::Build: item " + std::to_string(i);
    if (items[i].first == nullptr) return InvalidInput(where + ": null mesh");
    PB_RETURN_IF_ERROR(items[i].first->Validate().WithContext(where));
    if (!items[i].second.matrix().allFinite()) return InvalidInput(where + ": non-finite pose");
    total += items[i].first->triangles.size();
  }
  if (total > static_cast<size_t>(std::numeric_limits<int>::max() / 4)) {
    return InvalidInput("RayCaster::Build: too many triangles (" + std::to_string(total) + ")");
  }
  std::vector<Tri> tris;
  tris.reserve(total);
  std::vector<Eigen::Vector3d> centroids;
  std::vector<Eigen::AlignedBox3d> boxes;
  centroids.reserve(total);
  boxes.reserve(total);
  for (size_t i = 0; i < items.size(); ++i) {
    const Mesh& m = *items[i].first;
    const Pose& T = items[i].second;
    for (size_t k = 0; k < m.triangles.size(); ++k) {
      const Eigen::Vector3i& t = m.triangles[k];
      const Eigen::Vector3d a = T * m.vertices[t[0]].cast<double>();
      const Eigen::Vector3d b = T * m.vertices[t[1]].cast<double>();
      const Eigen::Vector3d c = T * m.vertices[t[2]].cast<double>();
      tris.push_back({a, b - a, c - a, static_cast<int>(i), static_cast<int>(k)});
      centroids.push_back((a + b + c) / 3.0);
      Eigen::AlignedBox3d box(a);
      box.extend(b);
      box.extend(c);
      boxes.push_back(box);
      rc.bounds_.extend(box);
    }
  }
  if (!tris.empty()) {
    std::vector<int> order(tris.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    rc.nodes_.reserve(2 * tris.size() / kLeafSize + 1);
    rc.nodes_.emplace_back();
    rc.BuildNode(0, 0, static_cast<int>(tris.size()), 0, order, centroids, boxes);
    rc.tris_.reserve(tris.size());
    for (int i : order) rc.tris_.push_back(tris[i]);
  }
  return rc;
}

// Fills nodes_[node] for the triangles order[first, first + count): binned SAH over the three axes
// of the centroid bounds; a node becomes a leaf when small, too deep, or when no split pays off.
void RayCaster::BuildNode(int node, int first, int count, int depth, std::vector<int>& order,
                          const std::vector<Eigen::Vector3d>& centroids,
                          const std::vector<Eigen::AlignedBox3d>& boxes) {
  Eigen::AlignedBox3d box, cbox;
  for (int i = first; i < first + count; ++i) {
    box.extend(boxes[order[i]]);
    cbox.extend(centroids[order[i]]);
  }
  nodes_[node].box = box;
  auto make_leaf = [&] {
    nodes_[node].first = first;
    nodes_[node].count = count;
  };
  if (count <= kLeafSize || depth >= kMaxDepth) return make_leaf();

  // Binned SAH: for each axis, bin centroids, sweep prefix/suffix boxes, keep the cheapest plane.
  double best_cost = std::numeric_limits<double>::infinity();
  int best_axis = -1, best_split = -1;
  const Eigen::Vector3d extent = cbox.sizes();
  for (int axis = 0; axis < 3; ++axis) {
    if (!(extent[axis] > 0.0)) continue;
    std::array<Eigen::AlignedBox3d, kNumBins> bin_box;
    std::array<int, kNumBins> bin_count{};
    const double scale = kNumBins / extent[axis];
    for (int i = first; i < first + count; ++i) {
      int b = static_cast<int>((centroids[order[i]][axis] - cbox.min()[axis]) * scale);
      b = std::min(std::max(b, 0), kNumBins - 1);
      bin_count[b]++;
      bin_box[b].extend(boxes[order[i]]);
    }
    std::array<double, kNumBins> right_area{};
    std::array<int, kNumBins> right_count{};
    Eigen::AlignedBox3d acc;
    int n = 0;
    for (int b = kNumBins - 1; b > 0; --b) {
      acc.extend(bin_box[b]);
      n += bin_count[b];
      right_area[b] = HalfArea(acc);
      right_count[b] = n;
    }
    acc.setEmpty();
    n = 0;
    for (int b = 0; b < kNumBins - 1; ++b) {  // split between bin b and b + 1
      acc.extend(bin_box[b]);
      n += bin_count[b];
      if (n == 0 || right_count[b + 1] == 0) continue;
      const double cost = HalfArea(acc) * n + right_area[b + 1] * right_count[b + 1];
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_split = b;
      }
    }
  }
  const double parent_area = HalfArea(box);
  const double leaf_cost = static_cast<double>(count);
  const double split_cost =
      parent_area > 0.0 ? kTraversalCost + best_cost / parent_area : std::numeric_limits<double>::infinity();
  if (best_axis < 0) {
    // All centroids coincide: nothing separates these triangles spatially.
    return make_leaf();
  }
  if (split_cost >= leaf_cost && count <= kMaxLeafSize) return make_leaf();

  const double scale = kNumBins / extent[best_axis];
  const double cmin = cbox.min()[best_axis];
  auto* mid_ptr = std::partition(order.data() + first, order.data() + first + count, [&](int t) {
    int b = static_cast<int>((centroids[t][best_axis] - cmin) * scale);
    b = std::min(std::max(b, 0), kNumBins - 1);
    return b <= best_split;
  });
  int mid = static_cast<int>(mid_ptr - order.data());
  if (mid == first || mid == first + count) {  // cannot happen with non-empty sides; be safe
    mid = first + count / 2;
    std::nth_element(order.data() + first, order.data() + mid, order.data() + first + count,
                     [&](int a, int b) { return centroids[a][best_axis] < centroids[b][best_axis]; });
  }
  const int left = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].first = left;
  nodes_[node].count = 0;
  BuildNode(left, first, mid - first, depth + 1, order, centroids, boxes);
  BuildNode(left + 1, mid, first + count - mid, depth + 1, order, centroids, boxes);
}

template <bool kAnyHit>
bool RayCaster::Traverse(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max,
                         double* t_best, int* tri_best) const {
  if (nodes_.empty()) return false;
  Eigen::Vector3d inv;
  for (int a = 0; a < 3; ++a) {
    // A zero component becomes a tiny one of positive sign: its slab is then (-inf, inf) or empty
    // exactly as in the limit, without the 0 * inf = NaN of the textbook test.
    const double da = d[a] != 0.0 ? d[a] : 1e-300;
    inv[a] = 1.0 / da;
    if (!std::isfinite(inv[a])) inv[a] = std::copysign(1e300, da);
  }
  bool found = false;
  double best = t_max;
  std::array<int, kStackSize> stack;
  int sp = 0;
  double t_enter;
  if (!HitBox(nodes_[0].box, o, inv, t_min, best, &t_enter)) return false;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& n = nodes_[stack[--sp]];
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        // Moller & Trumbore, "Fast, minimum storage ray-triangle intersection", JGT 1997.
        const Tri& tri = tris_[i];
        const Eigen::Vector3d p = d.cross(tri.e2);
        const double det = tri.e1.dot(p);
        if (det == 0.0 || !std::isfinite(det)) continue;
        const double inv_det = 1.0 / det;
        const Eigen::Vector3d s = o - tri.v0;
        const double u = s.dot(p) * inv_det;
        if (u < -kBaryEps || u > 1.0 + kBaryEps) continue;
        const Eigen::Vector3d q = s.cross(tri.e1);
        const double v = d.dot(q) * inv_det;
        if (v < -kBaryEps || u + v > 1.0 + kBaryEps) continue;
        const double t = tri.e2.dot(q) * inv_det;
        if (t <= t_min || t > best) continue;
        if (kAnyHit) {
          if (t < t_max) return true;
          continue;
        }
        // Ties (shared edges) keep the first triangle in traversal order: deterministic.
        if (t < best || !found) {
          best = t;
          *tri_best = i;
          found = true;
        }
      }
      continue;
    }
    // Push the far child first so the near one is visited first (prunes with the shrinking best).
    const Node& l = nodes_[n.first];
    const Node& r = nodes_[n.first + 1];
    double tl, tr;
    const bool hl = HitBox(l.box, o, inv, t_min, best, &tl);
    const bool hr = HitBox(r.box, o, inv, t_min, best, &tr);
    PB_CHECK(sp + 2 <= kStackSize);
    if (hl && hr) {
      if (tl <= tr) {
        stack[sp++] = n.first + 1;
        stack[sp++] = n.first;
      } else {
        stack[sp++] = n.first;
        stack[sp++] = n.first + 1;
      }
    } else if (hl) {
      stack[sp++] = n.first;
    } else if (hr) {
      stack[sp++] = n.first + 1;
    }
  }
  *t_best = best;
  return found;
}

std::optional<RayHit> RayCaster::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                                      double t_min) const {
  const double norm = dir.norm();
  PB_CHECK(norm > 0.0 && std::isfinite(norm) && origin.allFinite()) << "RayCaster::Cast: bad ray";
  const Eigen::Vector3d d = dir / norm;
  double t = 0.0;
  int tri = -1;
  if (!Traverse<false>(origin, d, t_min, t_max, &t, &tri)) return std::nullopt;
  const Tri& T = tris_[tri];
  RayHit hit;
  hit.t_m = t;
  hit.point = origin + t * d;
  hit.normal = T.e1.cross(T.e2).normalized();
  hit.item_index = T.item;
  hit.triangle_index = T.index;
  hit.instance_id = item_instance_ids_[T.item];
  return hit;
}

bool RayCaster::Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                         double t_min) const {
  const double norm = dir.norm();
  PB_CHECK(norm > 0.0 && std::isfinite(norm) && origin.allFinite()) << "RayCaster::Occluded: bad ray";
  double t = 0.0;
  int tri = -1;
  return Traverse<true>(origin, dir / norm, t_min, t_max, &t, &tri);
}

RenderedView RayCastView(const RayCaster& caster, const CameraIntrinsics& K, const Pose& T_world_cam,
                         const RayCastOptions& options) {
  PB_CHECK(K.width > 0 && K.height > 0 && K.fx > 0 && K.fy > 0) << "RayCastView: bad intrinsics";
  RenderedView view;
  view.intrinsics = K;
  view.T_world_cam = T_world_cam;
  view.depth = DepthImage(K.width, K.height, 1, 0.0f);
  if (options.mask) view.mask = MaskImage(K.width, K.height, 1, 0);
  if (options.normals) view.normals = NormalImage(K.width, K.height, 3, 0.0f);
  const Eigen::Matrix3d R = T_world_cam.linear();
  const Eigen::Vector3d origin = T_world_cam.translation();
  tbb::parallel_for(tbb::blocked_range<int>(0, K.height), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v != rows.end(); ++v) {
      for (int u = 0; u < K.width; ++u) {
        // Camera-frame ray with z = 1; z of a hit = t / |ray| (t along the unit direction).
        const Eigen::Vector3d ray_cam((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
        const double len = ray_cam.norm();
        const double t_min = options.z_near_m * len;
        const double t_max = options.z_far_m * len;
        const auto hit = caster.Cast(origin, R * ray_cam, t_max, t_min);
        if (!hit) continue;
        view.depth.at(u, v) = static_cast<float>(hit->t_m / len);
        if (options.mask) view.mask.at(u, v) = hit->instance_id;
        if (options.normals) {
          Eigen::Vector3d n = R.transpose() * hit->normal;
          if (n.dot(ray_cam) > 0.0) n = -n;
          for (int c = 0; c < 3; ++c) view.normals.at(u, v, c) = static_cast<float>(n[c]);
        }
      }
    }
  });
  return view;
}

DepthImage RayCastDepth(const RayCaster& caster, const CameraIntrinsics& intrinsics, const Pose& T_world_cam) {
  RayCastOptions options;
  options.mask = false;
  return RayCastView(caster, intrinsics, T_world_cam, options).depth;
}

}  // namespace perceptbench
