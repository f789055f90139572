#include "datasets/procedural/cad_library.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <set>
#include <utility>

#include "datasets/core/rng.h"
#include "datasets/procedural/builders.h"
#include "datasets/procedural/cad_internal.h"
#include "datasets/procedural/mesh_ops.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::procedural {
namespace cad_internal {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector3f;

// sRGB 8-bit to linear RGB in [0, 1] (IEC 61966-2-1 transfer function).
Vector3f Srgb(int r, int g, int b) {
  auto lin = [](int c) {
    const double s = c / 255.0;
    return static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
  };
  return {lin(r), lin(g), lin(b)};
}
uint8_t ToSrgb8(float linear) {
  const double l = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}

std::string FormatDouble(double x, int precision = 6) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), x, std::chars_format::general, precision);
  return std::string(buf, res.ptr);
}

Eigen::Matrix4d RotationAbout(const Vector3d& axis, double angle, const Vector3d& centre) {
  Eigen::Affine3d t = Eigen::Translation3d(centre) * Eigen::AngleAxisd(angle, axis.normalized()) *
                      Eigen::Translation3d(-centre);
  return t.matrix();
}
Symmetry Continuous(const Vector3d& axis, const Vector3d& offset) {
  Symmetry s;
  s.kind = Symmetry::Kind::kContinuous;
  s.axis = axis;
  s.offset = offset;
  return s;
}
Symmetry Discrete(const Eigen::Matrix4d& t) {
  Symmetry s;
  s.kind = Symmetry::Kind::kDiscrete;
  s.transform = t;
  return s;
}
// Proper rotations mapping an axis-aligned box (sides sx, sy, sz, centred at `c`) onto itself, identity
// excluded: the three half turns, plus quarter turns about an axis whose two cross sides are equal.
std::vector<Symmetry> BoxSymmetries(double sx, double sy, double sz, const Vector3d& c) {
  std::vector<Symmetry> out;
  const Vector3d axes[3] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
  const double sides[3] = {sx, sy, sz};
  for (int a = 0; a < 3; ++a) out.push_back(Discrete(RotationAbout(axes[a], M_PI, c)));
  for (int a = 0; a < 3; ++a) {
    if (std::abs(sides[(a + 1) % 3] - sides[(a + 2) % 3]) < 1e-12) {
      out.push_back(Discrete(RotationAbout(axes[a], M_PI / 2, c)));
      out.push_back(Discrete(RotationAbout(axes[a], -M_PI / 2, c)));
    }
  }
  return out;
}

// Rotation taking the builders' (u, v, w) frame to the world: u -> y, v -> z, w -> x (det +1). An extrusion of
// a polygon drawn in a vertical (y, z) plane along x.
Eigen::Affine3d UvwToYzx() {
  Eigen::Matrix3d r;
  r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return Eigen::Affine3d(r);
}
// u -> x, v -> z, w -> -y (a rotation of +90 degrees about x): a polygon in the (x, z) plane extruded along y.
Eigen::Affine3d UvwToXzy() { return Eigen::Affine3d(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX())); }

Mesh Transformed(Mesh m, const Eigen::Affine3d& t) {
  TransformMesh(m, t);
  return m;
}
Mesh Translated(Mesh m, const Vector3d& t) {
  TransformMesh(m, Eigen::Affine3d(Eigen::Translation3d(t)));
  return m;
}
Mesh Colored(Mesh m, const Vector3f& c) {
  SetUniformColor(m, c);
  return m;
}

}  // namespace cad_internal

namespace {

using namespace cad_internal;  // NOLINT(build/namespaces): the generators share these helpers

constexpr int kMaxInstancesPerCategory = 1000;

// Palettes (sRGB -> linear).
const std::vector<Vector3f>& PaintPalette() {
  static const std::vector<Vector3f> p = {Srgb(200, 40, 40),  Srgb(40, 90, 180),   Srgb(50, 150, 70),
                                          Srgb(230, 190, 40), Srgb(235, 235, 230), Srgb(30, 30, 35),
                                          Srgb(240, 120, 30), Srgb(120, 60, 150),  Srgb(150, 150, 155)};
  return p;
}
const Vector3f kMetal = Srgb(190, 192, 198);
const Vector3f kPaper = Srgb(238, 234, 222);
const Vector3f kCardboard = Srgb(190, 150, 100);
const Vector3f kTyre = Srgb(25, 25, 28);
const Vector3f kGlass = Srgb(35, 45, 55);
const Vector3f kBark = Srgb(95, 70, 50);

// Outer profile helpers for open containers: a flat bottom to `r0`, then `points` along a curve.
std::vector<ProfilePoint> Profile(std::initializer_list<std::pair<double, double>> rz, const Vector3f& c) {
  std::vector<ProfilePoint> p;
  for (const auto& [r, z] : rz) p.push_back({r, z, c});
  return p;
}

// ---------------------------------------------------------------------------------------------------------
// Indoor categories. Construction frame: resting on z = 0, axis of revolution = z.

Built Cylinder(Draw& d) {
  const double r = d.U(0.035, 0.02, 0.06), h = d.U(0.12, 0.05, 0.25);
  Built b;
  b.mesh = MakeRevolution(Profile({{0, 0}, {r, 0}, {r, h}, {0, h}}, d.Color(PaintPalette())), 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), {0, 0, h / 2}),
                  Discrete(RotationAbout(Vector3d::UnitX(), M_PI, {0, 0, h / 2}))};
  b.affordances = {"graspable", "rollable", "stackable_onto"};
  b.pose_dependent = {"rollable", "stackable_onto"};
  b.description = "plain closed cylinder";
  return b;
}

Built Can(Draw& d) {
  const double r = d.U(0.033, 0.026, 0.05), h = d.U(0.122, 0.07, 0.16);
  const Vector3f label = d.Color(PaintPalette());
  const Vector3f s = kMetal;
  // Recessed domed bottom, label band, tapered neck, rim and recessed lid (a 330 ml soda can at nominal).
  std::vector<ProfilePoint> p = {{0, 0.004, s},
                                 {r - 0.006, 0.0, s},
                                 {r - 0.003, 0.0, s},
                                 {r, 0.006, s},
                                 {r, 0.012, label},
                                 {r, h - 0.014, s},
                                 {r, h - 0.008, s},
                                 {r - 0.003, h, s},
                                 {r - 0.0045, h, s},
                                 {r - 0.005, h - 0.003, s},
                                 {0, h - 0.003, s}};
  Built b;
  b.mesh = MakeRevolution(p, 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"graspable", "rollable", "stackable_onto"};
  b.pose_dependent = {"rollable", "stackable_onto"};
  b.description = "drinks or food can with rims and a label band";
  return b;
}

Built Ball(Draw& d) {
  const double r = d.U(0.033, 0.03, 0.12);
  const std::vector<Vector3f> palette = {Srgb(205, 220, 60), Srgb(200, 40, 40), Srgb(40, 90, 180),
                                         Srgb(240, 120, 30), Srgb(235, 235, 230)};
  Built b;
  b.mesh = Translated(Colored(MakeIcosphere(r, r > 0.07 ? 4 : 3), d.Color(palette)), {0, 0, r});
  b.symmetries = {Continuous(Vector3d::UnitZ(), {0, 0, r}), Continuous(Vector3d::UnitX(), {0, 0, r})};
  b.affordances = {"rollable", "unstable"};
  if (r <= 0.07) b.affordances.push_back("graspable");
  b.description = "uniformly coloured ball";
  return b;
}

Built Box(Draw& d) {
  const double sx = d.U(0.19, 0.05, 0.35), sy = d.U(0.07, 0.03, 0.2), sz = d.U(0.28, 0.05, 0.35);
  Built b;
  b.mesh = Translated(Colored(MakeBox(sx, sy, sz), d.Color({kCardboard, Srgb(200, 40, 40), Srgb(40, 90, 180),
                                                             Srgb(235, 235, 230), Srgb(230, 190, 40)})),
                      {0, 0, sz / 2});
  b.symmetries = BoxSymmetries(sx, sy, sz, {0, 0, sz / 2});
  b.affordances = {"stackable_onto", "support"};
  if (std::min({sx, sy, sz}) <= 0.12) b.affordances.push_back("graspable");
  b.description = "closed rectangular box (cereal-box size at nominal)";
  return b;
}

Built Book(Draw& d) {
  const double w = d.U(0.15, 0.12, 0.22), h = d.U(0.22, 0.17, 0.30), t = d.U(0.025, 0.008, 0.06);
  const Vector3f cover = d.Color({Srgb(120, 30, 35), Srgb(30, 60, 120), Srgb(40, 100, 60), Srgb(30, 30, 35),
                                   Srgb(220, 200, 150), Srgb(200, 90, 30)});
  Mesh m = MakeBox(w, h, t);  // lying flat; spine at -x
  m.colors.assign(m.vertices.size(), kPaper);
  // MakeBox emits 4 vertices per face in the order (axis, sign) = (x,-) (x,+) (y,-) (y,+) (z,-) (z,+).
  for (int face : {0, 4, 5}) {
    for (int k = 0; k < 4; ++k) m.colors[4 * face + k] = cover;
  }
  Built b;
  b.mesh = Translated(std::move(m), {0, 0, t / 2});
  b.symmetries = {Discrete(RotationAbout(Vector3d::UnitX(), M_PI, {0, 0, t / 2}))};  // swaps the covers
  b.affordances = {"graspable", "stackable_onto", "support", "unstable"};
  b.pose_dependent = {"stackable_onto", "support", "unstable"};
  b.description = "closed book lying flat, spine at -x, pages on the other three sides";
  return b;
}

std::vector<Vector3d> Rect(double hx, double hy, double z) {
  return {{-hx, -hy, z}, {hx, -hy, z}, {hx, hy, z}, {-hx, hy, z}};
}

Built OpenBox(Draw& d) {
  const double sx = d.U(0.3, 0.12, 0.5), sy = d.U(0.2, 0.1, 0.4), h = d.U(0.15, 0.06, 0.3);
  const double t = d.U(0.004, 0.003, 0.008);
  const Vector3f outer = d.Color({kCardboard, Srgb(200, 40, 40), Srgb(40, 90, 180), Srgb(235, 235, 230)});
  const Vector3f inner = (outer * 0.85f).eval();
  // Outer bottom -> outer top -> inner top (the rim) -> inner floor; both end rings are capped.
  Built b;
  b.mesh = MakeLoft({Rect(sx / 2, sy / 2, 0), Rect(sx / 2, sy / 2, h), Rect(sx / 2 - t, sy / 2 - t, h),
                     Rect(sx / 2 - t, sy / 2 - t, t)},
                    {outer, outer, inner, inner});
  b.symmetries = {Discrete(RotationAbout(Vector3d::UnitZ(), M_PI, {0, 0, h / 2}))};
  if (std::abs(sx - sy) < 1e-12) b.symmetries.push_back(Discrete(RotationAbout(Vector3d::UnitZ(), M_PI / 2, {0, 0, h / 2})));
  b.affordances = {"containment"};
  if (std::min(sx, sy) <= 0.25) b.affordances.push_back("graspable");
  b.pose_dependent = {"containment"};
  b.description = "open-topped box with walls of constant thickness";
  b.extra["wall_thickness_m"] = FormatDouble(t);
  return b;
}

// Tapered open vessel: bottom radius rb, top radius rt, height h, wall thickness t.
std::vector<ProfilePoint> TaperedVessel(double rb, double rt, double h, double bevel, const Vector3f& c) {
  return Profile({{0, 0}, {rb - bevel, 0}, {rb - bevel * 0.3, bevel * 0.3}, {rb, bevel}, {rt, h}}, c);
}

Built Mug(Draw& d) {
  const double rt = d.U(0.041, 0.035, 0.05), h = d.U(0.095, 0.08, 0.12), t = d.U(0.005, 0.004, 0.006);
  const double rb = rt * d.U(0.95, 0.85, 1.0);
  const double bevel = 0.004;
  const Vector3f glaze = d.Color(PaintPalette());
  const Vector3f inside = d.Chance(0.5) ? glaze : Srgb(240, 240, 235);
  Built b;
  b.mesh = MakeRevolution(ThickenContainerProfile(TaperedVessel(rb, rt, h, bevel, glaze), t, inside), 48);
  // D-shaped handle in the xz plane at +x: an elliptic arc whose ends enter the wall horizontally and stop at
  // mid-wall (inside the wall material: the ends are hidden, the handle and the body interpenetrate there).
  const double reach = d.U(0.028, 0.022, 0.035), tube = d.U(0.0055, 0.0045, 0.007);
  const double z_top = h - d.U(0.016, 0.012, 0.022), z_bot = d.U(0.022, 0.016, 0.03);
  auto wall_mid = [&](double z) { return rb + (rt - rb) * (z - bevel) / (h - bevel) - t / 2; };
  const double zc = (z_top + z_bot) / 2, half = (z_top - z_bot) / 2;
  std::vector<Vector3d> path;
  const int steps = 24;
  for (int i = 0; i <= steps; ++i) {
    const double s = M_PI * i / steps;
    const double z = zc + half * std::cos(s);
    path.emplace_back(wall_mid(z) + reach * std::sin(s), 0.0, z);
  }
  b.mesh.Append(MakeTube(path, tube, 16, glaze));
  b.interpenetrating = true;
  b.affordances = {"containment", "graspable", "liquid_containment", "pourable"};
  b.pose_dependent = {"containment", "liquid_containment", "pourable"};
  b.description = "ceramic mug with a D-shaped handle at +x";
  b.extra["wall_thickness_m"] = FormatDouble(t);
  return b;
}

Built Cup(Draw& d) {
  const double rb = d.U(0.026, 0.022, 0.032), rt = d.U(0.037, 0.032, 0.045), h = d.U(0.095, 0.07, 0.12);
  const double t = d.U(0.002, 0.0015, 0.003);
  const Vector3f c = d.Color({kPaper, Srgb(200, 40, 40), Srgb(40, 90, 180), Srgb(50, 150, 70)});
  Built b;
  b.mesh = MakeRevolution(ThickenContainerProfile(TaperedVessel(rb, rt, h, 0.003, c), t, c), 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"containment", "graspable", "liquid_containment", "pourable"};
  b.pose_dependent = {"containment", "liquid_containment", "pourable"};
  b.description = "tapered drinking cup without handle";
  b.extra["wall_thickness_m"] = FormatDouble(t);
  return b;
}

Built Bowl(Draw& d) {
  const double R = d.U(0.08, 0.06, 0.1), h = d.U(0.06, 0.04, 0.08), t = d.U(0.004, 0.003, 0.005);
  const double rf = R * d.U(0.45, 0.35, 0.55);
  const Vector3f c = d.Color({Srgb(235, 235, 230), Srgb(200, 40, 40), Srgb(40, 90, 180), Srgb(230, 190, 40)});
  std::vector<ProfilePoint> outer = {{0, 0, c}, {rf, 0, c}};
  for (int k = 1; k <= 10; ++k) {  // quarter ellipse: horizontal at the foot, vertical at the rim
    const double s = k / 10.0 * M_PI / 2;
    outer.push_back({rf + (R - rf) * std::sin(s), h * (1 - std::cos(s)), c});
  }
  Built b;
  b.mesh = MakeRevolution(ThickenContainerProfile(outer, t, c), 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"containment", "graspable", "liquid_containment", "pourable"};
  b.pose_dependent = {"containment", "liquid_containment", "pourable"};
  b.description = "round bowl";
  b.extra["wall_thickness_m"] = FormatDouble(t);
  return b;
}

Built Plate(Draw& d) {
  const double R = d.U(0.13, 0.09, 0.14), h = d.U(0.022, 0.015, 0.03), t = d.U(0.004, 0.003, 0.005);
  const double rf = R * d.U(0.65, 0.55, 0.75);
  const Vector3f c = d.Color({Srgb(240, 240, 235), Srgb(235, 225, 200), Srgb(40, 90, 180), Srgb(200, 40, 40)});
  std::vector<ProfilePoint> outer = {{0, 0, c}, {rf, 0, c}};
  for (int k = 1; k <= 8; ++k) {  // rim rising smoothly from the flat centre
    const double s = k / 8.0;
    outer.push_back({rf + (R - rf) * s, h * std::pow(s, 1.5), c});
  }
  Built b;
  b.mesh = MakeRevolution(ThickenContainerProfile(outer, t, c), 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"graspable", "stackable_onto", "support"};
  b.pose_dependent = {"stackable_onto", "support"};
  b.description = "dinner plate with a rising rim";
  b.extra["wall_thickness_m"] = FormatDouble(t);
  return b;
}

Built Bottle(Draw& d) {
  const double H = d.U(0.25, 0.18, 0.32), R = d.U(0.035, 0.03, 0.045), rn = d.U(0.013, 0.011, 0.016);
  const double neck = H * d.U(0.2, 0.14, 0.24), shoulder = H * d.U(0.18, 0.12, 0.22);
  const double cap_h = std::min(0.022, 0.08 * H), cap_r = rn + 0.002;
  const double zb = H - cap_h - neck - shoulder;  // top of the straight body, >= 0.46 H
  const Vector3f body = d.Color({Srgb(60, 110, 60), Srgb(200, 215, 225), Srgb(110, 60, 30), Srgb(40, 90, 180),
                                  Srgb(235, 235, 230)});
  const Vector3f label = d.Color(PaintPalette());
  const Vector3f cap = d.Color({Srgb(200, 40, 40), Srgb(235, 235, 230), Srgb(30, 30, 35), Srgb(230, 190, 40)});
  std::vector<ProfilePoint> p = {{0, 0.004, body},       {R - 0.006, 0, body}, {R, 0.006, body},
                                 {R, zb * 0.3, label}, {R, zb * 0.85, body}, {R, zb, body}};
  for (int k = 1; k <= 6; ++k) {  // S-shaped shoulder from the body radius to the neck radius
    const double s = k / 6.0;
    p.push_back({rn + (R - rn) * (1 + std::cos(s * M_PI)) / 2, zb + shoulder * s, body});
  }
  p.push_back({rn, zb + shoulder + neck, cap});
  p.push_back({cap_r, zb + shoulder + neck, cap});
  p.push_back({cap_r, H, cap});
  p.push_back({0, H, cap});
  Built b;
  b.mesh = MakeRevolution(p, 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"graspable", "liquid_containment", "pourable", "rollable", "unstable"};
  b.pose_dependent = {"rollable", "unstable"};
  b.description = "capped bottle with shoulder, neck and label band (closed solid)";
  return b;
}

Built Cone(Draw& d) {
  const double R = d.U(0.05, 0.03, 0.1), h = d.U(0.12, 0.05, 0.3);
  Built b;
  b.mesh = MakeRevolution(Profile({{0, 0}, {R, 0}, {0, h}}, d.Color(PaintPalette())), 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
  b.affordances = {"graspable", "rollable"};
  b.pose_dependent = {"rollable"};
  b.description = "right circular cone";
  return b;
}

Built Torus(Draw& d) {
  const double R = d.U(0.05, 0.03, 0.1), r = R * d.U(0.3, 0.15, 0.4);
  const Vector3f c = d.Color(PaintPalette());
  std::vector<ProfilePoint> loop;
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * M_PI * i / 24;
    loop.push_back({R + r * std::cos(a), r + r * std::sin(a), c});
  }
  Built b;
  b.mesh = MakeRevolutionLoop(loop, 48);
  b.symmetries = {Continuous(Vector3d::UnitZ(), {0, 0, r}), Discrete(RotationAbout(Vector3d::UnitX(), M_PI, {0, 0, r}))};
  b.affordances = {"graspable", "rollable"};
  b.pose_dependent = {"rollable"};
  b.description = "ring torus";
  return b;
}

// The die's texture: a 3 x 2 atlas of square cells, one per face, pips as filled discs.
std::shared_ptr<RgbImage> DieAtlas(int cell, const Vector3f& body, const Vector3f& pip, const int values[6]) {
  auto img = std::make_shared<RgbImage>(3 * cell, 2 * cell, 3);
  const uint8_t bc[3] = {ToSrgb8(body.x()), ToSrgb8(body.y()), ToSrgb8(body.z())};
  const uint8_t pc[3] = {ToSrgb8(pip.x()), ToSrgb8(pip.y()), ToSrgb8(pip.z())};
  // Pip centres in cell coordinates (cu right, cv up) for 1..6.
  const std::vector<std::vector<Vector2d>> pips = {
      {{0.5, 0.5}},
      {{0.25, 0.25}, {0.75, 0.75}},
      {{0.25, 0.25}, {0.5, 0.5}, {0.75, 0.75}},
      {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}},
      {{0.25, 0.25}, {0.75, 0.25}, {0.5, 0.5}, {0.25, 0.75}, {0.75, 0.75}},
      {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.5}, {0.75, 0.5}, {0.25, 0.75}, {0.75, 0.75}}};
  const double pip_r = 0.09;
  for (int face = 0; face < 6; ++face) {
    const int col = face % 3, row = face / 3;
    for (int py = 0; py < cell; ++py) {
      for (int px = 0; px < cell; ++px) {
        const double cu = (px + 0.5) / cell, cv = 1.0 - (py + 0.5) / cell;
        bool in_pip = false;
        for (const auto& c : pips[values[face] - 1]) in_pip |= (Vector2d(cu, cv) - c).norm() <= pip_r;
        for (int k = 0; k < 3; ++k) img->at(col * cell + px, row * cell + py, k) = in_pip ? pc[k] : bc[k];
      }
    }
  }
  return img;
}

Built Die(Draw& d) {
  const double s = d.U(0.016, 0.012, 0.03);
  const bool red = d.Chance(0.3);
  const Vector3f body = red ? Srgb(200, 30, 30) : Srgb(245, 245, 240);
  const Vector3f pip = red ? Srgb(245, 245, 240) : Srgb(20, 20, 20);
  // Faces in MakeBox order (x,-) (x,+) (y,-) (y,+) (z,-) (z,+); opposite faces sum to 7.
  const int values[6] = {5, 2, 4, 3, 6, 1};
  const int cell = 64;
  Mesh m = MakeBox(s, s, s);
  m.texture = DieAtlas(cell, body, pip, values);
  m.colors.assign(m.vertices.size(), body);
  const float du[4] = {-1, 1, 1, -1}, dv[4] = {-1, -1, 1, 1};  // MakeBox's corner order within a face
  const float inset = 0.5f / cell;                              // keep samples off the neighbouring cell
  for (int face = 0; face < 6; ++face) {
    const int col = face % 3, row = face / 3;
    for (int k = 0; k < 4; ++k) {
      const float cu = du[k] > 0 ? 1 - inset : inset, cv = dv[k] > 0 ? 1 - inset : inset;
      // OpenGL / OBJ convention: v = 0 at the bottom row of the image.
      m.uvs.emplace_back((col + cu) / 3.0f, 1.0f - (row + 1 - cv) / 2.0f);
    }
  }
  Built b;
  b.mesh = Translated(std::move(m), {0, 0, s / 2});
  // The cube's 24 rotations are broken by the pips: no symmetry.
  b.affordances = {"graspable", "stackable_onto"};
  b.description = "six-sided die, pips in a generated texture (+x:2 -x:5 +y:3 -y:4 +z:1 -z:6)";
  b.extra["texture"] = "die_pips_atlas";
  b.extra["pips"] = "+x:2 -x:5 +y:3 -y:4 +z:1 -z:6";
  return b;
}

Built PlanePatch(Draw& d) {
  const double sx = d.U(0.6, 0.2, 1.2), sy = d.U(0.4, 0.2, 1.0), t = 0.005;
  Built b;
  b.mesh = Translated(Colored(MakeBox(sx, sy, t), d.Color({Srgb(160, 120, 80), Srgb(150, 150, 155),
                                                            Srgb(235, 235, 230), Srgb(60, 60, 65)})),
                      {0, 0, t / 2});
  b.symmetries = BoxSymmetries(sx, sy, t, {0, 0, t / 2});
  b.affordances = {"stackable_onto", "support"};
  b.description = "planar patch, a 5 mm slab so that it is closed";
  return b;
}

// ---------------------------------------------------------------------------------------------------------
// Outdoor categories (sizes of real street objects, metres). Construction frame: ground at z = 0.

// Arc of radius `ra` centred (xc, zc), from the left to the right intersection with the line z = zl, over the top.
void AppendArch(std::vector<Vector2d>& poly, double xc, double zc, double ra, double zl, int steps) {
  const double dz = zl - zc;
  const double dx = std::sqrt(ra * ra - dz * dz);
  const double a0 = std::atan2(dz, dx);  // angle of the right intersection (negative: below the centre)
  for (int i = 0; i <= steps; ++i) {
    const double a = (M_PI - a0) + (2 * a0 - M_PI) * i / steps;  // from pi - a0 down to a0
    poly.emplace_back(xc + ra * std::cos(a), zc + ra * std::sin(a));
  }
}

Mesh Wheel(double r, double width) {
  const double hw = width / 2, shoulder = std::min(0.025, 0.2 * width);
  std::vector<ProfilePoint> p = {{0, -hw, kMetal},         {0.62 * r, -hw, kTyre}, {r - shoulder, -hw, kTyre},
                                 {r, -hw + shoulder, kTyre}, {r, hw - shoulder, kTyre}, {r - shoulder, hw, kTyre},
                                 {0.62 * r, hw, kMetal},   {0, hw, kMetal}};
  return Transformed(MakeRevolution(p, 32), UvwToXzy());  // axis z -> y
}

Built Car(Draw& d) {
  const double L = d.U(4.4, 3.6, 5.0), W = d.U(1.8, 1.6, 1.95), H = d.U(1.45, 1.35, 1.75);
  const double rw = d.U(0.32, 0.29, 0.37), clearance = d.U(0.16, 0.13, 0.22), wheelbase = L * d.U(0.6, 0.56, 0.64);
  const double tyre_w = d.U(0.2, 0.17, 0.24);
  const double arch_r = rw + 0.05;
  const double belt = std::max(H * d.U(0.62, 0.58, 0.66), rw + arch_r + 0.08);
  const double hood = L * d.U(0.28, 0.24, 0.32), boot = L * d.U(0.2, 0.12, 0.24);
  const Vector3f paint = d.Color(PaintPalette());
  // Lower body: side silhouette in (x, z) with two wheel arches, extruded across the full width.
  std::vector<Vector2d> body = {{-L / 2 + 0.12, clearance}};
  AppendArch(body, -wheelbase / 2, rw, arch_r, clearance, 10);
  AppendArch(body, wheelbase / 2, rw, arch_r, clearance, 10);
  body.insert(body.end(), {{L / 2 - 0.12, clearance},
                           {L / 2, clearance + 0.18},
                           {L / 2, belt - 0.12},
                           {L / 2 - 0.15, belt},
                           {-L / 2 + 0.1, belt},
                           {-L / 2, belt - 0.15},
                           {-L / 2, clearance + 0.2}});
  ExtrusionColors body_c;
  body_c.bottom = body_c.top = paint;
  body_c.sides = {paint};
  Built b;
  b.mesh = Transformed(MakeExtrusion(body, -W / 2, W / 2, body_c), UvwToXzy());
  // Cabin (greenhouse): trapezoid from the beltline to the roof, sunk 3 cm into the body (interpenetrating).
  const double rise = H - belt;
  const double base_front = L / 2 - hood, base_rear = -L / 2 + boot;
  const double roof_front = base_front - 1.3 * rise, roof_rear = std::min(base_rear + 0.7 * rise, roof_front - 0.4);
  std::vector<Vector2d> cabin = {{base_rear, belt - 0.03}, {base_front, belt - 0.03}, {roof_front, H}, {roof_rear, H}};
  ExtrusionColors cabin_c;
  cabin_c.bottom = cabin_c.top = kGlass;          // the side windows
  cabin_c.sides = {paint, kGlass, paint, kGlass};  // floor, windscreen, roof, rear window
  const double wc = W - 0.12;
  b.mesh.Append(Transformed(MakeExtrusion(cabin, -wc / 2, wc / 2, cabin_c), UvwToXzy()));
  // Wheels inside the arches (they do not touch the body).
  const double wy = W / 2 - tyre_w / 2 - 0.015;
  for (double x : {-wheelbase / 2, wheelbase / 2}) {
    for (double y : {-wy, wy}) b.mesh.Append(Translated(Wheel(rw, tyre_w), {x, y, rw}));
  }
  b.interpenetrating = true;
  b.description = "passenger car (body with wheel arches, cabin, four wheels), front at +x";
  return b;
}

Built Pedestrian(Draw& d) {
  const double height = d.U(1.75, 1.55, 1.95), s = height / 1.75;
  const Vector3f skin = d.Color({Srgb(225, 185, 150), Srgb(190, 140, 100), Srgb(120, 80, 55), Srgb(240, 205, 175)});
  const Vector3f shirt = d.Color(PaintPalette());
  const Vector3f trousers = d.Color({Srgb(40, 50, 80), Srgb(30, 30, 35), Srgb(110, 100, 80), Srgb(90, 90, 95)});
  const Vector3f shoes = Srgb(40, 35, 30);
  const double stride = d.U(0.0, -0.3, 0.3);  // leg swing, radians
  Built b;
  Mesh& m = b.mesh;
  for (int side : {-1, 1}) {
    const Vector3d hip(0, side * 0.09 * s, 0.88 * s);
    const double a = side * stride;
    const Vector3d ankle = hip + 0.8 * s * Vector3d(std::sin(a), 0.01 * side, -std::cos(a));
    m.Append(MakeCapsule(hip, ankle, 0.065 * s, 16, trousers));
    m.Append(MakeCapsule(ankle + Vector3d(-0.04 * s, 0, -0.03 * s), ankle + Vector3d(0.14 * s, 0, -0.03 * s),
                         0.045 * s, 12, shoes));
    // Arms swing opposite to the legs.
    const Vector3d shoulder(0, side * 0.22 * s, 1.45 * s);
    const double arm = -0.6 * a;
    const Vector3d elbow = shoulder + 0.28 * s * Vector3d(std::sin(arm), 0.1 * side, -std::cos(arm));
    const Vector3d wrist = elbow + 0.26 * s * Vector3d(std::sin(arm) + 0.15, 0.0, -std::cos(arm));
    m.Append(MakeCapsule(shoulder, elbow, 0.045 * s, 12, shirt));
    m.Append(MakeCapsule(elbow, wrist, 0.038 * s, 12, skin));
  }
  m.Append(Translated(MakeEllipsoid({0.11 * s, 0.17 * s, 0.12 * s}, 2, trousers), {0, 0, 0.93 * s}));
  m.Append(Translated(MakeEllipsoid({0.12 * s, 0.2 * s, 0.3 * s}, 3, shirt), {0, 0, 1.21 * s}));
  m.Append(MakeCapsule({0, 0, 1.48 * s}, {0, 0, 1.56 * s}, 0.05 * s, 12, skin));
  m.Append(Translated(MakeEllipsoid({0.1 * s, 0.085 * s, 0.115 * s}, 3, skin), {0.01 * s, 0, height - 0.115 * s}));
  b.interpenetrating = true;
  b.description = "standing or walking person, facing +x";
  b.extra["height_m"] = FormatDouble(height);
  return b;
}

// Smooth random bumps on the unit sphere: sum of a few cosine waves along random directions, in [-1, 1].
struct Lumps {
  std::vector<Vector3d> dirs;
  std::vector<double> freq, phase;
  Lumps(Draw& d, int n) {
    for (int i = 0; i < n; ++i) {
      const double z = 2 * d.Uniform01() - 1, a = 2 * M_PI * d.Uniform01();
      dirs.emplace_back(std::sqrt(1 - z * z) * std::cos(a), std::sqrt(1 - z * z) * std::sin(a), z);
      freq.push_back(2.0 + 3.0 * d.Uniform01());
      phase.push_back(2 * M_PI * d.Uniform01());
    }
  }
  double operator()(const Vector3d& unit) const {
    double v = 0;
    for (size_t i = 0; i < dirs.size(); ++i) v += std::cos(freq[i] * unit.dot(dirs[i]) + phase[i]);
    return dirs.empty() ? 0.0 : v / dirs.size();
  }
};

Mesh LumpyCanopy(Draw& d, const Vector3d& semi, const Vector3f& green) {
  Mesh m = MakeIcosphere(1.0, 3);
  const Lumps lumps(d, 6);  // drawn for the nominal model too: the canopy's shape is part of every variant
  m.colors.resize(m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Vector3d u = m.vertices[i].cast<double>();
    const double l = lumps(u);
    m.vertices[i] = (u.cwiseProduct(semi) * (1.0 + 0.12 * l)).cast<float>();
    m.colors[i] = (green * static_cast<float>(0.85 + 0.25 * l)).cwiseMin(1.0f);
  }
  m.ComputeVertexNormals();
  return m;
}

Built Tree(Draw& d) {
  Built b;
  const bool conifer = d.Chance(0.35);
  if (!conifer) {
    const double trunk_h = d.U(2.2, 1.5, 3.5), r = d.U(0.15, 0.08, 0.3);
    const double rxy = d.U(2.0, 1.2, 3.5), rz = rxy * d.U(0.9, 0.7, 1.3);
    const double top = trunk_h + 0.5 * rz;  // the trunk ends inside the canopy
    b.mesh = MakeRevolution(Profile({{0, 0}, {1.3 * r, 0}, {r, 0.3}, {0.7 * r, top}, {0, top}}, kBark), 24);
    Mesh canopy = LumpyCanopy(d, {rxy, rxy * d.U(1.0, 0.85, 1.15), rz},
                              d.Color({Srgb(60, 120, 45), Srgb(80, 130, 40), Srgb(45, 100, 50)}));
    b.mesh.Append(Translated(std::move(canopy), {0, 0, trunk_h + 0.8 * rz}));
    b.description = "deciduous tree: trunk and a lumpy ellipsoidal canopy";
    b.extra["tree_kind"] = "deciduous";
  } else {
    const double total = d.U(8, 4, 15), r = d.U(0.15, 0.1, 0.25), base_r = total * d.U(0.2, 0.15, 0.28);
    const double trunk_h = 0.2 * total;
    b.mesh = MakeRevolution(Profile({{0, 0}, {1.3 * r, 0}, {r, 0.3}, {0.5 * r, 0.7 * total}, {0, 0.7 * total}}, kBark),
                            24);
    const Vector3f green = d.Color({Srgb(35, 80, 45), Srgb(45, 90, 50)});
    const int tiers = 3;
    for (int i = 0; i < tiers; ++i) {  // stacked, overlapping cones
      const double z0 = trunk_h + i * (total - trunk_h) * 0.27;
      const double rr = base_r * (1.0 - 0.25 * i), hh = (total - z0) * (i + 1 == tiers ? 1.0 : 0.6);
      b.mesh.Append(MakeRevolution(Profile({{0, z0}, {rr, z0}, {0, z0 + hh}}, green), 24));
    }
    b.description = "conifer: trunk and three stacked cones";
    b.extra["tree_kind"] = "conifer";
  }
  b.interpenetrating = true;
  return b;
}

Built Building(Draw& d) {
  Built b;
  const Vector3f wall = d.Color({Srgb(200, 190, 170), Srgb(170, 90, 70), Srgb(220, 220, 215), Srgb(150, 150, 150)});
  const Vector3f roof = d.Color({Srgb(90, 90, 95), Srgb(140, 60, 45), Srgb(60, 60, 65)});
  if (!d.Chance(0.4)) {
    const int floors = d.Int(3, 1, 8);
    const double sx = d.U(12, 6, 30), sy = d.U(10, 6, 20), h = floors * 3.0 + 0.5;
    Mesh m = MakeBox(sx, sy, h);
    m.colors.assign(m.vertices.size(), wall);
    for (int k = 0; k < 4; ++k) m.colors[4 * 5 + k] = roof;  // +z face
    b.mesh = Translated(std::move(m), {0, 0, h / 2});
    b.symmetries = {Discrete(RotationAbout(Vector3d::UnitZ(), M_PI, {0, 0, h / 2}))};
    b.description = "flat-roofed block";
    b.extra["floors"] = std::to_string(floors);
  } else {
    const int floors = d.Int(1, 1, 2);
    const double sx = d.U(10, 7, 14), sy = d.U(8, 6, 10), hw = floors * 2.8;
    const double hr = sy / 2 * std::tan(d.U(35, 25, 45) * M_PI / 180);
    // Gable profile in (y, z), extruded along x; edges: floor, right wall, right roof, left roof, left wall.
    std::vector<Vector2d> gable = {{-sy / 2, 0}, {sy / 2, 0}, {sy / 2, hw}, {0, hw + hr}, {-sy / 2, hw}};
    ExtrusionColors c;
    c.bottom = c.top = wall;
    c.sides = {wall, wall, roof, roof, wall};
    b.mesh = Transformed(MakeExtrusion(gable, -sx / 2, sx / 2, c), UvwToYzx());
    b.symmetries = {Discrete(RotationAbout(Vector3d::UnitZ(), M_PI, {0, 0, (hw + hr) / 2}))};
    b.description = "house with a gabled roof";
    b.extra["floors"] = std::to_string(floors);
  }
  b.affordances = {"support"};
  return b;
}

Built Trunk(Draw& d) {
  const double h = d.U(2.5, 1.5, 4.0), r = d.U(0.2, 0.1, 0.4);
  const int levels = 14, segments = 24;
  // Irregular bark: radius modulated by low harmonics whose phases drift with height; root flare at the base.
  std::vector<double> amp(3), phase0(3), drift(3);
  for (int k = 0; k < 3; ++k) {
    amp[k] = 0.03 + 0.05 * d.Uniform01();
    phase0[k] = 2 * M_PI * d.Uniform01();
    drift[k] = (d.Uniform01() - 0.5) * 2.0;
  }
  std::vector<std::vector<Vector3d>> rings;
  std::vector<Vector3f> colors;
  for (int i = 0; i < levels; ++i) {
    const double z = h * i / (levels - 1);
    const double base = r * (1 - 0.2 * z / h) + 0.4 * r * std::exp(-z / 0.15);
    std::vector<Vector3d> ring;
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * M_PI * j / segments;
      double f = 1;
      for (int k = 0; k < 3; ++k) f += amp[k] * std::cos((k + 2) * a + phase0[k] + drift[k] * z);
      ring.emplace_back(base * f * std::cos(a), base * f * std::sin(a), z);
    }
    rings.push_back(std::move(ring));
    colors.push_back((kBark * static_cast<float>(0.9 + 0.2 * ((i * 7) % 5) / 4.0)).eval());
  }
  Built b;
  b.mesh = MakeLoft(rings, colors);
  b.description = "bare tree trunk, irregular section, root flare, cut flat at the top";
  return b;
}

Built Pole(Draw& d) {
  const double h = d.U(6, 3, 10), r = d.U(0.1, 0.06, 0.15), rt = 0.65 * r;
  const Vector3f c = d.Color({Srgb(150, 150, 155), Srgb(40, 70, 50), Srgb(35, 35, 38)});
  Built b;
  b.mesh = MakeRevolution(Profile({{0, 0}, {r + 0.06, 0}, {r + 0.06, 0.35}, {r, 0.42}, {rt, h}, {0, h + 0.03}}, c), 24);
  if (d.Chance(0.5)) {
    // Street light: an arm bending out along +x with a lamp head; the arm starts inside the pole.
    const double bend = 0.5, reach = d.U(1.5, 1.0, 2.5), z0 = h - 0.3;
    std::vector<Vector3d> path;
    for (int i = 0; i <= 8; ++i) {
      const double a = M_PI - (M_PI / 2) * i / 8;
      path.emplace_back(bend + bend * std::cos(a), 0, z0 + bend * std::sin(a));
    }
    path.emplace_back(reach, 0, z0 + bend);
    b.mesh.Append(MakeTube(path, 0.04, 12, c));
    b.mesh.Append(Translated(Colored(MakeBox(0.5, 0.25, 0.12), c), {reach, 0, z0 + bend - 0.02}));
    b.interpenetrating = true;
    b.description = "street-light pole with an arm at +x";
    b.extra["pole_kind"] = "street_light";
  } else {
    b.symmetries = {Continuous(Vector3d::UnitZ(), Vector3d::Zero())};
    b.description = "plain tapered pole on a base";
    b.extra["pole_kind"] = "plain";
  }
  return b;
}

Built TrafficSign(Draw& d) {
  const std::vector<std::string> kinds = {"circle", "triangle", "octagon", "rectangle", "diamond"};
  const std::string kind = d.Pick(kinds);
  const double post_r = d.U(0.03, 0.025, 0.04), centre_z = d.U(2.3, 2.0, 2.8), thick = 0.012;
  std::vector<Vector2d> plate;  // in (y, z) about the plate centre
  Vector3f front;
  if (kind == "circle") {
    const double rad = d.U(0.6, 0.6, 0.9) / 2;
    for (int i = 0; i < 32; ++i) plate.emplace_back(rad * std::cos(2 * M_PI * i / 32), rad * std::sin(2 * M_PI * i / 32));
    front = d.Pick(std::vector<Vector3f>{Srgb(200, 30, 30), Srgb(30, 70, 170)});
  } else if (kind == "triangle") {
    const double side = d.U(0.9, 0.6, 1.2), hh = side * std::sqrt(3.0) / 2;
    plate = {{-side / 2, -hh / 3}, {side / 2, -hh / 3}, {0, 2 * hh / 3}};
    front = Srgb(240, 200, 40);
  } else if (kind == "octagon") {
    const double rad = d.U(0.75, 0.6, 0.9) / 2 / std::cos(M_PI / 8);
    for (int i = 0; i < 8; ++i) {
      const double a = M_PI / 8 + i * M_PI / 4;
      plate.emplace_back(rad * std::cos(a), rad * std::sin(a));
    }
    front = Srgb(200, 30, 30);
  } else if (kind == "rectangle") {
    const double w = d.U(0.6, 0.4, 1.0), hh = d.U(0.6, 0.4, 0.8);
    plate = {{-w / 2, -hh / 2}, {w / 2, -hh / 2}, {w / 2, hh / 2}, {-w / 2, hh / 2}};
    front = d.Pick(std::vector<Vector3f>{Srgb(30, 70, 170), Srgb(40, 120, 60), Srgb(240, 240, 235)});
  } else {
    const double rad = d.U(0.7, 0.6, 0.9) / 2;
    plate = {{0, -rad}, {rad, 0}, {0, rad}, {-rad, 0}};
    front = Srgb(240, 200, 40);
  }
  double top = 0;
  for (auto& p : plate) {
    p.y() += centre_z;
    top = std::max(top, p.y());
  }
  const Vector3f metal = Srgb(150, 150, 155);
  Built b;
  b.mesh = MakeRevolution(Profile({{0, 0}, {post_r, 0}, {post_r, top - 0.03}, {0, top}}, metal), 16);
  // Plate in front of the post (+x), its back 4 mm inside the post (interpenetrating).
  ExtrusionColors c;
  c.bottom = metal;  // back, facing -x
  c.top = front;     // face, facing +x
  c.sides = {Srgb(235, 235, 230)};
  const double x0 = post_r - 0.004;
  b.mesh.Append(Transformed(MakeExtrusion(plate, x0, x0 + thick, c), UvwToYzx()));
  b.interpenetrating = true;
  b.description = kind + " traffic sign on a post, facing +x";
  b.extra["sign_shape"] = kind;
  return b;
}

// ---------------------------------------------------------------------------------------------------------

struct CategoryInfo {
  const char* name;
  bool indoor;
  Generator make;
  bool tool = false;  // one of paper p04's tools (CadEnvironment::kTools; indoor)
};

const std::vector<CategoryInfo>& Registry() {
  static const std::vector<CategoryInfo> r = [] {
    std::vector<CategoryInfo> c = {
        {"cylinder", true, Cylinder},     {"can", true, Can},
        {"ball", true, Ball},             {"box", true, Box},
        {"book", true, Book},             {"open_box", true, OpenBox},
        {"mug", true, Mug},               {"cup", true, Cup},
        {"bowl", true, Bowl},             {"plate", true, Plate},
        {"bottle", true, Bottle},         {"cone", true, Cone},
        {"torus", true, Torus},           {"die", true, Die},
        {"plane_patch", true, PlanePatch}, {"car", false, Car},
        {"pedestrian", false, Pedestrian}, {"tree", false, Tree},
        {"building", false, Building},    {"trunk", false, Trunk},
        {"pole", false, Pole},            {"traffic_sign", false, TrafficSign},
    };
    for (const auto& t : ToolCategories()) c.push_back({t.name, true, t.make, true});
    return c;
  }();
  return r;
}

std::string Join(std::vector<std::string> v, bool sort) {
  if (sort) std::sort(v.begin(), v.end());
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::string ValidNames() { return Join(CadCategories(), false); }

}  // namespace

std::vector<std::string> CadCategories(CadEnvironment environment) {
  std::vector<std::string> out;
  for (const auto& c : Registry()) {
    const bool listed = environment == CadEnvironment::kAll ||
                        (environment == CadEnvironment::kTools ? c.tool
                                                               : !c.tool && (environment == CadEnvironment::kIndoor) == c.indoor);
    if (listed) out.push_back(c.name);
  }
  return out;
}

std::string CadModelId(const std::string& category, int variant) {
  std::string v = std::to_string(variant);
  if (v.size() < 2) v = "0" + v;
  return category + "_" + v;
}

Status CadLibrarySpec::Validate() const {
  std::set<std::string> seen;
  const auto valid = CadCategories();
  for (const auto& c : categories) {
    if (std::find(valid.begin(), valid.end(), c) == valid.end()) {
      return InvalidInput("categories: unknown CAD category '" + c + "'; valid: " + ValidNames());
    }
    if (!seen.insert(c).second) return InvalidInput("categories: '" + c + "' is listed twice");
  }
  if (instances_per_category < 1 || instances_per_category > kMaxInstancesPerCategory) {
    return InvalidInput("instances_per_category: " + std::to_string(instances_per_category) + " is outside [1, " +
                        std::to_string(kMaxInstancesPerCategory) + "]");
  }
  return Status::Ok();
}

Result<CadModel> MakeCadModel(const std::string& category, int variant, uint64_t seed) {
  const CategoryInfo* info = nullptr;
  for (const auto& c : Registry()) {
    if (category == c.name) info = &c;
  }
  if (info == nullptr) return InvalidInput("unknown CAD category '" + category + "'; valid: " + ValidNames());
  if (variant < 0) return InvalidInput("CAD model variant " + std::to_string(variant) + " is negative");
  const std::string id = CadModelId(category, variant);
  Draw draw(seed, id, variant == 0);
  Built built = info->make(draw);

  auto mesh = std::make_shared<Mesh>(std::move(built.mesh));
  const Vector3d shift = CenterOnBounds(*mesh);
  PB_RETURN_IF_ERROR(mesh->Validate().WithContext("procedural model " + id));
  CadModel model;
  model.id = id;
  model.category = category;
  const MassProperties mp = ComputeMassProperties(*mesh);
  model.center_of_mass = mp.center_of_mass.cast<float>();
  const Eigen::Matrix4d to_model = Eigen::Affine3d(Eigen::Translation3d(shift)).matrix();
  for (Symmetry s : built.symmetries) {
    if (s.kind == Symmetry::Kind::kContinuous) {
      s.offset += shift;
    } else {
      s.transform = to_model * s.transform * to_model.inverse();
    }
    model.symmetries.push_back(s);
  }
  const Eigen::Vector3f size = mesh->Bounds().sizes();
  auto& md = model.metadata;
  md = std::move(built.extra);
  md["environment"] = info->indoor ? "indoor" : "outdoor";
  md["affordances"] = Join(built.affordances, true);
  md["pose_dependent_affordances"] = Join(built.pose_dependent, true);
  md["description"] = built.description;
  md["dimensions_m"] = FormatDouble(size.x(), 5) + " " + FormatDouble(size.y(), 5) + " " + FormatDouble(size.z(), 5);
  md["volume_m3"] = FormatDouble(mp.volume_m3);
  md["interpenetrating_parts"] = built.interpenetrating ? "true" : "false";
  md["generator"] = "perceptbench_procedural_v1";
  md["variant"] = std::to_string(variant);
  md["seed"] = std::to_string(seed);
  model.mesh = std::move(mesh);
  return model;
}

Result<std::vector<CadModel>> MakeCadLibrary(const CadLibrarySpec& spec) {
  PB_RETURN_IF_ERROR(spec.Validate().WithContext("CadLibrarySpec"));
  const std::vector<std::string> categories = spec.categories.empty() ? CadCategories() : spec.categories;
  std::vector<CadModel> models;
  models.reserve(categories.size() * spec.instances_per_category);
  for (const auto& c : categories) {
    for (int v = 0; v < spec.instances_per_category; ++v) {
      PB_ASSIGN_OR_RETURN(CadModel m, MakeCadModel(c, v, spec.seed));
      models.push_back(std::move(m));
    }
  }
  return models;
}

}  // namespace perceptbench::procedural
