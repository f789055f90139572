#include "datasets/trajectories/tum_io.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <string_view>
#include <vector>

#include "datasets/core/atomic_file.h"

namespace perceptbench {
namespace {

void AppendNumber(double v, std::string* out) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);  // shortest exact round-trip form
  out->append(buf, r.ptr);
}

std::vector<std::string_view> SplitColumns(std::string_view line) {
  std::vector<std::string_view> cols;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) cols.push_back(line.substr(start, i - start));
  }
  return cols;
}

bool ParseDouble(std::string_view s, double* out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

// One pose line (already split) into `pose`; the error says what is wrong (no location).
std::string ParsePoseLine(const std::vector<std::string_view>& cols, double tolerance, StampedPose* pose) {
  if (cols.size() != 8) {
    return "expected 8 columns (timestamp tx ty tz qx qy qz qw), got " + std::to_string(cols.size());
  }
  double v[8];
  static const char* kNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  for (int i = 0; i < 8; ++i) {
    if (!ParseDouble(cols[i], &v[i])) return std::string(kNames[i]) + ": not a finite number: '" + std::string(cols[i]) + "'";
  }
  pose->timestamp_s = v[0];
  pose->translation = Eigen::Vector3d(v[1], v[2], v[3]);
  pose->rotation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);  // Eigen's constructor order is w, x, y, z
  const double norm = pose->rotation.norm();
  if (std::abs(norm - 1.0) > tolerance) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "quaternion norm %.6g is not 1 (tolerance %.3g)", norm, tolerance);
    return buf;
  }
  return "";
}

}  // namespace

std::string FormatTumTrajectory(const Trajectory& trajectory) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose& p : trajectory) {
    const double v[8] = {p.timestamp_s,    p.translation.x(), p.translation.y(), p.translation.z(),
                         p.rotation.x(),   p.rotation.y(),    p.rotation.z(),    p.rotation.w()};
    for (int i = 0; i < 8; ++i) {
      if (i > 0) out += ' ';
      AppendNumber(v[i], &out);
    }
    out += '\n';
  }
  return out;
}

Result<Trajectory> ParseTumTrajectory(const std::string& text, const std::string& where, double tolerance) {
  Trajectory out;
  size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_no;
    const std::vector<std::string_view> cols = SplitColumns(line);
    if (cols.empty() || cols[0][0] == '#') continue;
    StampedPose pose;
    const std::string error = ParsePoseLine(cols, tolerance, &pose);
    const std::string at = where + ":" + std::to_string(line_no) + ": ";
    if (!error.empty()) return InvalidInput(at + error);
    if (!out.empty() && !(pose.timestamp_s > out.back().timestamp_s)) {
      return InvalidInput(at + "timestamp " + std::string(cols[0]) + " is not after the previous line's");
    }
    out.push_back(pose);
  }
  return out;
}

Result<Trajectory> ReadTumTrajectory(const std::string& path, double tolerance) {
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  return ParseTumTrajectory(text, path, tolerance);
}

Status WriteTumTrajectory(const std::string& path, const Trajectory& trajectory) {
  return WriteFileAtomic(path, FormatTumTrajectory(trajectory));
}

}  // namespace perceptbench
