#include "datasets/procedural/builders.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "datasets/core/check.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::procedural {
namespace {

// Collects shared vertices and coloured triangles, then splits vertices per colour and per crease.
class MeshBuilder {
 public:
  int AddVertex(const Eigen::Vector3d& p) {
    vertices_.push_back(p);
    return static_cast<int>(vertices_.size()) - 1;
  }
  // Triangles that repeat a vertex (the collapsed half of a quad next to a pole) are dropped.
  void AddTriangle(int a, int b, int c, const Eigen::Vector3f& color) {
    if (a == b || b == c || a == c) return;
    triangles_.emplace_back(a, b, c);
    colors_.push_back(color);
  }
  Mesh Build(double crease_angle_deg) const {
    Mesh m;
    std::map<std::tuple<int, float, float, float>, int> remap;
    m.triangles.resize(triangles_.size());
    for (size_t f = 0; f < triangles_.size(); ++f) {
      const Eigen::Vector3f& c = colors_[f];
      for (int k = 0; k < 3; ++k) {
        const int v = triangles_[f][k];
        const auto key = std::make_tuple(v, c.x(), c.y(), c.z());
        auto it = remap.find(key);
        if (it == remap.end()) {
          it = remap.emplace(key, static_cast<int>(m.vertices.size())).first;
          m.vertices.push_back(vertices_[v].cast<float>());
          m.colors.push_back(c);
        }
        m.triangles[f][k] = it->second;
      }
    }
    OrientOutward(m);
    ComputeCreaseNormals(m, crease_angle_deg);
    return m;
  }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<Eigen::Vector3f> colors_;
};

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double SignedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += Cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// Emits the cap of `ring` (vertex ids `ids`, positions `ring`); `reverse` flips the triangles' order.
void AddCap(MeshBuilder& b, const std::vector<Eigen::Vector3d>& ring, const std::vector<int>& ids, bool reverse,
            const Eigen::Vector3f& color) {
  // Newell normal: robust plane normal of a polygon; project by dropping its dominant axis.
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < ring.size(); ++i) n += ring[i].cross(ring[(i + 1) % ring.size()]);
  int drop = 0;
  n.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  std::vector<Eigen::Vector2d> poly;
  poly.reserve(ring.size());
  for (const auto& p : ring) poly.emplace_back(p[u], p[v]);
  for (const auto& t : TriangulatePolygon(poly)) {
    if (reverse) {
      b.AddTriangle(ids[t[2]], ids[t[1]], ids[t[0]], color);
    } else {
      b.AddTriangle(ids[t[0]], ids[t[1]], ids[t[2]], color);
    }
  }
}

std::vector<Eigen::Vector3d> Circle(double r, double z, int segments) {
  std::vector<Eigen::Vector3d> ring;
  ring.reserve(segments);
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    ring.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return ring;
}

}  // namespace

std::vector<Eigen::Vector3i> TriangulatePolygon(const std::vector<Eigen::Vector2d>& polygon) {
  const int n = static_cast<int>(polygon.size());
  PB_CHECK(n >= 3) << "polygon needs 3 points, has " << n;
  const double sign = SignedArea(polygon) >= 0 ? 1.0 : -1.0;
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(n - 2);
  auto inside = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
    // Inclusive test in the polygon's orientation.
    return sign * Cross2(b - a, p - a) >= 0 && sign * Cross2(c - b, p - b) >= 0 && sign * Cross2(a - c, p - c) >= 0;
  };
  while (idx.size() > 3) {
    const int m = static_cast<int>(idx.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      const int ia = idx[(i + m - 1) % m], ib = idx[i], ic = idx[(i + 1) % m];
      const Eigen::Vector2d &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (sign * Cross2(b - a, c - b) <= 0) continue;  // reflex or collinear corner
      bool blocked = false;
      for (int j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        const Eigen::Vector2d& p = polygon[j];
        if (p == a || p == b || p == c) continue;
        if (inside(p, a, b, c)) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      tris.emplace_back(ia, ib, ic);
      idx.erase(idx.begin() + i);
      clipped = true;
    }
    if (!clipped) {
      // Only collinear or numerically degenerate corners left: clip the first one to terminate.
      tris.emplace_back(idx[m - 1], idx[0], idx[1]);
      idx.erase(idx.begin());
    }
  }
  tris.emplace_back(idx[0], idx[1], idx[2]);
  return tris;
}

Mesh MakeLoft(const std::vector<std::vector<Eigen::Vector3d>>& rings, const std::vector<Eigen::Vector3f>& band_colors,
              const LoftOptions& options) {
  const int nr = static_cast<int>(rings.size());
  PB_CHECK(nr >= 2) << "a loft needs 2 rings, has " << nr;
  PB_CHECK(band_colors.size() == rings.size()) << band_colors.size() << " colours for " << nr << " rings";
  size_t n = 0;
  for (const auto& r : rings) n = std::max(n, r.size());
  PB_CHECK(n >= 3) << "rings need 3 points";
  for (int i = 0; i < nr; ++i) {
    const bool end = (i == 0 || i == nr - 1) && !options.closed_loop;
    PB_CHECK(rings[i].size() == n || (end && rings[i].size() == 1)) << "ring " << i << " has " << rings[i].size()
                                                                   << " points, expected " << n;
  }
  MeshBuilder b;
  std::vector<std::vector<int>> ids(nr);
  for (int i = 0; i < nr; ++i) {
    for (const auto& p : rings[i]) ids[i].push_back(b.AddVertex(p));
  }
  auto band = [&](int i, int j, const Eigen::Vector3f& color) {
    const auto& A = ids[i];
    const auto& B = ids[j];
    for (size_t s = 0; s < n; ++s) {
      const size_t s1 = (s + 1) % n;
      const int a0 = A.size() == 1 ? A[0] : A[s], a1 = A.size() == 1 ? A[0] : A[s1];
      const int b0 = B.size() == 1 ? B[0] : B[s], b1 = B.size() == 1 ? B[0] : B[s1];
      b.AddTriangle(a0, a1, b1, color);
      b.AddTriangle(a0, b1, b0, color);
    }
  };
  for (int i = 0; i + 1 < nr; ++i) band(i, i + 1, band_colors[i]);
  if (options.closed_loop) {
    band(nr - 1, 0, band_colors.back());
  } else {
    // Side bands use ring edges s -> s+1 on the first ring, so its cap runs the other way; vice versa last.
    if (options.cap_first && rings.front().size() > 1) AddCap(b, rings.front(), ids.front(), true, band_colors.front());
    if (options.cap_last && rings.back().size() > 1) AddCap(b, rings.back(), ids.back(), false, band_colors.back());
  }
  return b.Build(options.crease_angle_deg);
}

Mesh MakeRevolution(const std::vector<ProfilePoint>& profile, int segments, double crease_angle_deg) {
  PB_CHECK(profile.size() >= 3) << "a revolution profile needs 3 points";
  PB_CHECK(segments >= 3);
  PB_CHECK(profile.front().r == 0.0 && profile.back().r == 0.0) << "profile must start and end on the axis";
  std::vector<std::vector<Eigen::Vector3d>> rings;
  std::vector<Eigen::Vector3f> colors;
  for (size_t i = 0; i < profile.size(); ++i) {
    const auto& p = profile[i];
    if (i > 0) {
      PB_CHECK(p.r != profile[i - 1].r || p.z != profile[i - 1].z) << "profile point " << i << " repeats";
    }
    if (i == 0 || i + 1 == profile.size()) {
      rings.push_back({Eigen::Vector3d(0, 0, p.z)});
    } else {
      PB_CHECK(p.r > 0) << "interior profile point " << i << " touches the axis";
      rings.push_back(Circle(p.r, p.z, segments));
    }
    colors.push_back(p.color);
  }
  LoftOptions opt;
  opt.crease_angle_deg = crease_angle_deg;
  return MakeLoft(rings, colors, opt);
}

Mesh MakeRevolutionLoop(const std::vector<ProfilePoint>& loop, int segments, double crease_angle_deg) {
  PB_CHECK(loop.size() >= 3) << "a closed profile needs 3 points";
  std::vector<std::vector<Eigen::Vector3d>> rings;
  std::vector<Eigen::Vector3f> colors;
  for (const auto& p : loop) {
    PB_CHECK(p.r > 0) << "closed profile touches the axis";
    rings.push_back(Circle(p.r, p.z, segments));
    colors.push_back(p.color);
  }
  LoftOptions opt;
  opt.closed_loop = true;
  opt.crease_angle_deg = crease_angle_deg;
  return MakeLoft(rings, colors, opt);
}

std::vector<ProfilePoint> ThickenContainerProfile(const std::vector<ProfilePoint>& outer, double thickness,
                                                  const Eigen::Vector3f& inner_color) {
  const size_t m = outer.size();
  PB_CHECK(m >= 2) << "container profile needs 2 points";
  PB_CHECK(outer.front().r == 0.0 && outer.back().r > 0) << "container profile runs from the axis to the lip";
  PB_CHECK(thickness > 0);
  auto pt = [&](size_t i) { return Eigen::Vector2d(outer[i].r, outer[i].z); };
  std::vector<Eigen::Vector2d> dir(m - 1), left(m - 1);
  for (size_t i = 0; i + 1 < m; ++i) {
    dir[i] = (pt(i + 1) - pt(i)).normalized();
    left[i] = Eigen::Vector2d(-dir[i].y(), dir[i].x());  // +90 degrees: the material side of the outer wall
  }
  std::vector<Eigen::Vector2d> inner(m);
  for (size_t i = 0; i < m; ++i) {
    if (i == 0) {
      Eigen::Vector2d q = pt(0) + thickness * left[0];
      if (std::abs(dir[0].x()) > 1e-12) q -= (q.x() / dir[0].x()) * dir[0];  // slide back onto the axis
      q.x() = 0.0;
      inner[0] = q;
    } else if (i + 1 == m) {
      inner[i] = pt(i) + thickness * left[i - 1];
    } else {
      const Eigen::Vector2d n = (left[i - 1] + left[i]).normalized();
      inner[i] = pt(i) + n * (thickness / n.dot(left[i]));
    }
  }
  std::vector<ProfilePoint> out(outer.begin(), outer.end());
  for (size_t k = 0; k < m; ++k) {
    const size_t i = m - 1 - k;
    if (i > 0) PB_CHECK(inner[i].x() > 0) << "wall thickness " << thickness << " exceeds the profile radius";
    out.push_back({inner[i].x(), inner[i].y(), inner_color});
  }
  return out;
}

Mesh MakeExtrusion(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1, const ExtrusionColors& colors,
                   double crease_angle_deg) {
  const size_t n = polygon.size();
  PB_CHECK(n >= 3) << "extrusion polygon needs 3 points";
  PB_CHECK(z1 > z0);
  PB_CHECK(colors.sides.empty() || colors.sides.size() == 1 || colors.sides.size() == n);
  MeshBuilder b;
  std::vector<int> bottom(n), top(n);
  for (size_t i = 0; i < n; ++i) bottom[i] = b.AddVertex({polygon[i].x(), polygon[i].y(), z0});
  for (size_t i = 0; i < n; ++i) top[i] = b.AddVertex({polygon[i].x(), polygon[i].y(), z1});
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const Eigen::Vector3f c = colors.sides.empty()       ? kDefaultColor
                              : colors.sides.size() == 1 ? colors.sides[0]
                                                         : colors.sides[i];
    b.AddTriangle(bottom[i], bottom[j], top[j], c);
    b.AddTriangle(bottom[i], top[j], top[i], c);
  }
  for (const auto& t : TriangulatePolygon(polygon)) {
    b.AddTriangle(bottom[t[2]], bottom[t[1]], bottom[t[0]], colors.bottom);
    b.AddTriangle(top[t[0]], top[t[1]], top[t[2]], colors.top);
  }
  return b.Build(crease_angle_deg);
}

Mesh MakeTube(const std::vector<Eigen::Vector3d>& path, double radius, int segments, const Eigen::Vector3f& color) {
  const size_t k = path.size();
  PB_CHECK(k >= 2) << "a tube path needs 2 points";
  PB_CHECK(radius > 0 && segments >= 3);
  std::vector<Eigen::Vector3d> tangent(k);
  for (size_t i = 0; i < k; ++i) {
    if (i == 0) {
      tangent[i] = (path[1] - path[0]).normalized();
    } else if (i + 1 == k) {
      tangent[i] = (path[i] - path[i - 1]).normalized();
    } else {
      tangent[i] = ((path[i + 1] - path[i]).normalized() + (path[i] - path[i - 1]).normalized()).normalized();
    }
  }
  // Parallel transport: rotate the previous normal by the rotation taking the previous tangent to this one.
  Eigen::Vector3d normal = tangent[0].unitOrthogonal();
  std::vector<std::vector<Eigen::Vector3d>> rings;
  for (size_t i = 0; i < k; ++i) {
    if (i > 0) {
      normal = Eigen::Quaterniond::FromTwoVectors(tangent[i - 1], tangent[i]) * normal;
      normal = (normal - normal.dot(tangent[i]) * tangent[i]).normalized();
    }
    const Eigen::Vector3d binormal = tangent[i].cross(normal);
    std::vector<Eigen::Vector3d> ring;
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      ring.push_back(path[i] + radius * (std::cos(a) * normal + std::sin(a) * binormal));
    }
    rings.push_back(std::move(ring));
  }
  return MakeLoft(rings, std::vector<Eigen::Vector3f>(k, color));
}

Mesh MakeCapsule(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius, int segments,
                 const Eigen::Vector3f& color) {
  const double length = (p1 - p0).norm();
  PB_CHECK(length > 0 && radius > 0);
  const int arc = std::max(2, segments / 4);
  std::vector<ProfilePoint> profile;
  profile.push_back({0.0, -radius, color});
  for (int i = 1; i <= arc; ++i) {  // bottom hemisphere, latitude -90 .. 0 degrees
    const double phi = -M_PI / 2 + (M_PI / 2) * i / arc;
    profile.push_back({radius * std::cos(phi), radius * std::sin(phi), color});
  }
  for (int i = 0; i < arc; ++i) {  // top hemisphere, latitude 0 .. 90 degrees (pole added below)
    const double phi = (M_PI / 2) * i / arc;
    profile.push_back({radius * std::cos(phi), length + radius * std::sin(phi), color});
  }
  profile.push_back({0.0, length + radius, color});
  Mesh m = MakeRevolution(profile, segments, 40.0);
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translate(p0);
  pose.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (p1 - p0) / length));
  TransformMesh(m, pose);
  return m;
}

Mesh MakeEllipsoid(const Eigen::Vector3d& semi_axes, int subdivisions, const Eigen::Vector3f& color) {
  Mesh m = MakeIcosphere(1.0, subdivisions);
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d p = m.vertices[i].cast<double>();
    m.vertices[i] = p.cwiseProduct(semi_axes).cast<float>();
    m.normals[i] = p.cwiseQuotient(semi_axes).normalized().cast<float>();  // gradient of the implicit surface
  }
  SetUniformColor(m, color);
  return m;
}

}  // namespace perceptbench::procedural
