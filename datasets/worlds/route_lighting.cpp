// The per-pose lighting file of a route (routes.h): WriteRouteLighting / ReadRouteLighting.
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/core/atomic_file.h"
#include "datasets/worlds/routes.h"

namespace perceptbench::worlds {
namespace {

constexpr size_t kColumns = 11;  // timestamp lap floor dx dy dz intensity r g b ambient

void AppendNumber(double v, std::string* out) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);  // shortest exact round-trip form
  out->append(buf, r.ptr);
}

bool ParseNumber(const std::string& s, double* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

}  // namespace

Status WriteRouteLighting(const Route& route, const std::string& path) {
  const size_t n = route.trajectory.size();
  if (route.lap.size() != n || route.floor.size() != n || route.lighting.size() != n) {
    return InvalidInput(path + ": route lap / floor / lighting sizes differ from the trajectory's");
  }
  std::string text = "# timestamp lap floor dx dy dz intensity r g b ambient\n";
  for (size_t k = 0; k < n; ++k) {
    const LightingParams& l = route.lighting[k];
    AppendNumber(route.trajectory[k].timestamp_s, &text);
    text += " " + std::to_string(route.lap[k]) + " " + std::to_string(route.floor[k]);
    for (double v : {l.direction_cam[0], l.direction_cam[1], l.direction_cam[2], l.intensity, l.colour[0], l.colour[1],
                     l.colour[2], l.ambient}) {
      text += ' ';
      AppendNumber(v, &text);
    }
    text += '\n';
  }
  return WriteFileAtomic(path, text);
}

Status ReadRouteLighting(const std::string& path, Route* route) {
  std::ifstream in(path);
  if (!in) return IoError(path + ": cannot open");
  std::vector<int> laps, floors;
  std::vector<LightingParams> lighting;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::istringstream cols(line);
    std::vector<double> v;
    for (std::string c; cols >> c;) {
      double x = 0.0;
      if (!ParseNumber(c, &x)) return InvalidInput(where + "not a number: \"" + c + "\"");
      v.push_back(x);
    }
    if (v.size() != kColumns) {
      return InvalidInput(where + "expected 11 columns (timestamp lap floor dx dy dz intensity r g b ambient), got " +
                          std::to_string(v.size()));
    }
    const size_t k = laps.size();
    if (k < route->trajectory.size() && v[0] != route->trajectory[k].timestamp_s) {
      return InvalidInput(where + "timestamp differs from the trajectory's pose " + std::to_string(k));
    }
    LightingParams l;
    l.direction_cam = {v[3], v[4], v[5]};
    l.intensity = v[6];
    l.colour = {v[7], v[8], v[9]};
    l.ambient = v[10];
    laps.push_back(static_cast<int>(v[1]));
    floors.push_back(static_cast<int>(v[2]));
    lighting.push_back(l);
  }
  if (laps.size() != route->trajectory.size()) {
    return InvalidInput(path + ": " + std::to_string(laps.size()) + " lines for " +
                        std::to_string(route->trajectory.size()) + " poses");
  }
  route->lap = std::move(laps);
  route->floor = std::move(floors);
  route->lighting = std::move(lighting);
  return Status::Ok();
}

}  // namespace perceptbench::worlds
