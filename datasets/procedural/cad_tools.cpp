// The ten textureless tools and components of paper p04 (edgelet constellations, Fig. 5): parts_box, plier,
// wood, driver, wrench, stapler, e_driver, charger, hammer, block. The paper prints no sizes or shapes, only the
// names; each model here is a real-world object of that name at a typical size (given per generator), with one
// albedo (textureless: its edges come from the silhouette and the creases). "box" is already the library's
// cereal-box category, so the paper's box is `parts_box`; "e-driver" is `e_driver` (snake_case names).
//
// Construction frame: lying (or standing) on z = 0 in its usual resting pose, long axis along x. Variants >= 1
// scale the whole model by s in [0.85, 1.15] (the spread of one tool type across makers) and jitter the albedo.
#include <utility>

#include "datasets/procedural/builders.h"
#include "datasets/procedural/cad_internal.h"
#include "datasets/procedural/primitives.h"

namespace perceptbench::procedural::cad_internal {
namespace {

// One colour on every face of an extrusion.
ExtrusionColors Uniform(const Vector3f& c) {
  ExtrusionColors colors;
  colors.bottom = c;
  colors.top = c;
  colors.sides = {c};
  return colors;
}

std::vector<Vector2d> Scaled(std::vector<Vector2d> polygon, double s) {
  for (auto& p : polygon) p *= s;
  return polygon;
}

// An axis-aligned cuboid resting on z = 0, with its box symmetries (uniform albedo).
Built Cuboid(double sx, double sy, double sz, const Vector3f& c, const std::string& description) {
  Built b;
  b.mesh = Translated(Colored(MakeBox(sx, sy, sz), c), {0, 0, sz / 2});
  b.symmetries = BoxSymmetries(sx, sy, sz, {0, 0, sz / 2});
  b.affordances = {"graspable", "stackable_onto", "support"};
  b.description = description;
  return b;
}

// A graspable tool of one closed mesh or of appended parts (`interpenetrating`: some parts overlap).
Built HandTool(Mesh mesh, const std::string& description, bool interpenetrating = false) {
  Built b;
  b.mesh = std::move(mesh);
  b.interpenetrating = interpenetrating;
  b.affordances = {"graspable"};
  b.description = description;
  return b;
}

// Circle of radius r around (cx, cy), `n` points counter-clockwise from angle a0 to a1 (radians, inclusive).
void AppendArc(std::vector<Vector2d>& poly, double cx, double cy, double r, double a0, double a1, int n) {
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    poly.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
}

// A small box of electronic parts or screws: 120 x 80 x 50 mm.
Built PartsBox(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  return Cuboid(0.12 * s, 0.08 * s, 0.05 * s, d.Color({Srgb(225, 225, 218)}), "small closed parts box");
}

// Combination pliers, 180 mm long, jaws closed, handles opening to 70 mm, 12 mm thick, lying flat.
Built Plier(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const std::vector<Vector2d> outline = {{0.090, -0.004}, {0.090, 0.004},  {0.050, 0.012},   {0.025, 0.014},
                                         {-0.090, 0.035}, {-0.090, 0.022}, {0.010, 0.003},   {0.010, -0.003},
                                         {-0.090, -0.022}, {-0.090, -0.035}, {0.025, -0.014}, {0.050, -0.012}};
  Mesh mesh = MakeExtrusion(Scaled(outline, s), 0.0, 0.012 * s, Uniform(d.Color({Srgb(70, 72, 78)})));
  return HandTool(std::move(mesh), "combination pliers lying flat, jaws at +x");
}

// An off-cut of 45 x 20 mm softwood batten, 300 mm long.
Built Wood(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  return Cuboid(0.30 * s, 0.045 * s, 0.02 * s, d.Color({Srgb(205, 165, 115)}), "rectangular piece of wood");
}

// Flat-blade screwdriver, 200 mm: a 90 mm handle of 28 mm diameter and a 6 mm shaft, lying on the table.
Built Driver(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const double r_handle = 0.014 * s, r_shaft = 0.003 * s;
  const Vector3f c = d.Color({Srgb(200, 40, 40)});
  Built b;
  b.mesh = MakeTube({{0, 0, r_handle}, {0.09 * s, 0, r_handle}}, r_handle, 16, c);
  b.mesh.Append(MakeTube({{0.085 * s, 0, r_handle}, {0.20 * s, 0, r_handle}}, r_shaft, 12, c));
  b.interpenetrating = true;  // the shaft starts 5 mm inside the handle
  b.affordances = {"graspable", "rollable"};
  b.description = "screwdriver lying on the table, tip at +x";
  return b;
}

// Combination spanner, 170 mm, 6 mm thick: an open-end jaw (slot 13 mm) at +x, a closed ring end at -x.
Built Wrench(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const Vector3f c = d.Color({Srgb(175, 177, 183)});
  const double thick = 0.006 * s, head_r = 0.018 * s, slot_w = 0.0065 * s, slot_depth = 0.016 * s;
  const double cx = 0.067 * s;
  std::vector<Vector2d> jaw;  // a C around (cx, 0) opening towards +x
  const double a0 = std::asin(slot_w / head_r);
  AppendArc(jaw, cx, 0.0, head_r, a0, 2 * M_PI - a0, 24);
  const double mouth_x = cx + head_r * std::cos(a0);
  jaw.push_back({mouth_x - slot_depth, -slot_w});
  jaw.push_back({mouth_x - slot_depth, slot_w});
  std::vector<Vector2d> ring;
  AppendArc(ring, -0.070 * s, 0.0, 0.015 * s, 0.0, 2 * M_PI * 23 / 24, 24);
  const double hw = 0.0075 * s;
  const std::vector<Vector2d> shaft = {{-0.065 * s, -hw}, {0.055 * s, -hw}, {0.055 * s, hw}, {-0.065 * s, hw}};
  Mesh mesh = MakeExtrusion(jaw, 0.0, thick, Uniform(c));
  mesh.Append(MakeExtrusion(ring, 0.0, thick, Uniform(c)));
  mesh.Append(MakeExtrusion(shaft, 0.0005 * s, thick - 0.0005 * s, Uniform(c)));
  // The shaft runs into both heads.
  return HandTool(std::move(mesh), "combination spanner lying flat, open end at +x", /*interpenetrating=*/true);
}

// Desktop stapler, 160 x 40 x 62 mm: base plate and a closed arm, side profile extruded across y.
Built Stapler(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const std::vector<Vector2d> side = {{0.0, 0.0},     {0.16, 0.0},   {0.16, 0.012},  {0.05, 0.012},
                                      {0.05, 0.018},  {0.155, 0.022}, {0.158, 0.040}, {0.10, 0.050},
                                      {0.02, 0.062},  {0.0, 0.055}};
  Mesh mesh = Transformed(MakeExtrusion(Scaled(side, s), -0.02 * s, 0.02 * s, Uniform(d.Color({Srgb(40, 40, 45)}))),
                       UvwToXzy());
  return HandTool(std::move(mesh), "desktop stapler standing on its base, front at +x");
}

// Cordless (electric) screwdriver in pistol form, 150 x 45 x 135 mm (a Bosch IXO class tool), with a 30 mm bit.
Built EDriver(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const Vector3f c = d.Color({Srgb(40, 130, 90)});
  const std::vector<Vector2d> side = {{0.02, 0.0},  {0.065, 0.0},  {0.07, 0.09}, {0.15, 0.095},
                                      {0.15, 0.13}, {0.0, 0.135},  {0.0, 0.095}};
  Mesh mesh = Transformed(MakeExtrusion(Scaled(side, s), -0.0225 * s, 0.0225 * s, Uniform(c)), UvwToXzy());
  mesh.Append(MakeTube({{0.145 * s, 0, 0.1125 * s}, {0.18 * s, 0, 0.1125 * s}}, 0.004 * s, 12, c));
  // The bit starts 5 mm inside the body.
  return HandTool(std::move(mesh), "cordless screwdriver standing on its grip, bit at +x", /*interpenetrating=*/true);
}

// Plug-in charger, 90 x 45 x 30 mm with rounded corners (6 mm) and a 50 mm cable stub of 6 mm diameter.
Built Charger(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const Vector3f c = d.Color({Srgb(235, 235, 230)});
  const double hx = 0.045 * s, hy = 0.0225 * s, r = 0.006 * s, h = 0.03 * s;
  std::vector<Vector2d> outline;
  AppendArc(outline, hx - r, -hy + r, r, -M_PI / 2, 0.0, 5);
  AppendArc(outline, hx - r, hy - r, r, 0.0, M_PI / 2, 5);
  AppendArc(outline, -hx + r, hy - r, r, M_PI / 2, M_PI, 5);
  AppendArc(outline, -hx + r, -hy + r, r, M_PI, 1.5 * M_PI, 5);
  Mesh mesh = MakeExtrusion(outline, 0.0, h, Uniform(c));
  mesh.Append(MakeTube({{hx - 0.003 * s, 0, h / 2}, {hx + 0.05 * s, 0, h / 2}}, 0.003 * s, 12, c));
  // The cable stub starts 3 mm inside the body.
  return HandTool(std::move(mesh), "rounded charger body with a cable stub at +x", /*interpenetrating=*/true);
}

// Claw hammer, 330 mm: a 300 x 30 x 22 mm handle and a 130 mm head (25 mm face, claw tapering to 8 mm).
Built Hammer(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  const Vector3f c = d.Color({Srgb(120, 80, 50)});
  const std::vector<Vector2d> handle = {{-0.15, -0.015}, {0.15, -0.015}, {0.15, 0.015}, {-0.15, 0.015}};
  const std::vector<Vector2d> head = {{0.145, -0.045}, {0.17, -0.045}, {0.17, 0.04},
                                      {0.162, 0.085},  {0.154, 0.085}, {0.145, 0.04}};
  Mesh mesh = MakeExtrusion(Scaled(handle, s), 0.003 * s, 0.025 * s, Uniform(c));
  mesh.Append(MakeExtrusion(Scaled(head, s), 0.0, 0.028 * s, Uniform(c)));
  // The handle runs into the head.
  return HandTool(std::move(mesh), "claw hammer lying flat, head at +x, claw towards +y", /*interpenetrating=*/true);
}

// A small solid block (a machined or wooden block), 60 x 40 x 30 mm.
Built Block(Draw& d) {
  const double s = d.U(1.0, 0.85, 1.15);
  return Cuboid(0.06 * s, 0.04 * s, 0.03 * s, d.Color({Srgb(40, 90, 180)}), "small rectangular block");
}

}  // namespace

const std::vector<ToolCategory>& ToolCategories() {
  static const std::vector<ToolCategory> tools = {
      {"parts_box", PartsBox}, {"plier", Plier}, {"wood", Wood},       {"driver", Driver},   {"wrench", Wrench},
      {"stapler", Stapler},    {"e_driver", EDriver}, {"charger", Charger}, {"hammer", Hammer}, {"block", Block},
  };
  return tools;
}

}  // namespace perceptbench::procedural::cad_internal
