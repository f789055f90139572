// TUM list files (rgb.txt, depth.txt), rgb/depth association and ground-truth interpolation.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "datasets/sequences/tum_files_internal.h"

namespace perceptbench::tum_internal {

std::string FormatTimestamp(double timestamp_s) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", timestamp_s);
  return buf;
}

std::string FormatList(const std::vector<TumListEntry>& entries, const std::vector<std::string>& header) {
  std::string out;
  for (const std::string& line : header) out += "# " + line + "\n";
  for (const TumListEntry& e : entries) out += FormatTimestamp(e.timestamp_s) + " " + e.file + "\n";
  return out;
}

namespace {

// The problem with a list line's file name, or "" when it names a file inside the folder.
std::string FileNameProblem(const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return "file name '" + file + "' is absolute (names are relative to the folder)";
  for (const auto& part : p) {
    if (part == "..") return "file name '" + file + "' leaves the folder ('..')";
  }
  return "";
}

}  // namespace

Result<std::vector<TumListEntry>> ParseList(const std::string& text, const std::string& where) {
  std::vector<TumListEntry> out;
  std::istringstream lines(text);
  std::string line;
  for (int line_no = 1; std::getline(lines, line); ++line_no) {
    std::istringstream columns(line);
    std::vector<std::string> cols;
    for (std::string c; columns >> c;) cols.push_back(c);
    if (cols.empty() || cols[0][0] == '#') continue;
    const std::string at = where + ":" + std::to_string(line_no) + ": ";
    if (cols.size() != 2) {
      return InvalidInput(at + "expected 2 columns (timestamp filename), got " + std::to_string(cols.size()));
    }
    TumListEntry e;
    const std::string& stamp = cols[0];
    const auto parsed = std::from_chars(stamp.data(), stamp.data() + stamp.size(), e.timestamp_s);
    if (parsed.ec != std::errc() || parsed.ptr != stamp.data() + stamp.size() || !std::isfinite(e.timestamp_s)) {
      return InvalidInput(at + "timestamp: not a finite number: '" + stamp + "'");
    }
    if (!out.empty() && !(e.timestamp_s > out.back().timestamp_s)) {
      return InvalidInput(at + "timestamp " + stamp + " is not after the previous line's");
    }
    e.file = cols[1];
    if (const std::string problem = FileNameProblem(e.file); !problem.empty()) return InvalidInput(at + problem);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<std::pair<size_t, size_t>> AssociateTimes(const std::vector<double>& a, const std::vector<double>& b,
                                                      double max_difference_s) {
  std::vector<std::tuple<double, size_t, size_t>> candidates;
  size_t first = 0;  // the first b not before a_i - max_difference_s (a is increasing)
  for (size_t i = 0; i < a.size(); ++i) {
    while (first < b.size() && b[first] < a[i] - max_difference_s) ++first;
    for (size_t j = first; j < b.size() && b[j] <= a[i] + max_difference_s; ++j) {
      candidates.emplace_back(std::abs(a[i] - b[j]), i, j);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> a_used(a.size(), false), b_used(b.size(), false);
  std::vector<std::pair<size_t, size_t>> matches;
  for (const auto& [difference, i, j] : candidates) {
    if (a_used[i] || b_used[j]) continue;
    a_used[i] = b_used[j] = true;
    matches.emplace_back(i, j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

std::optional<StampedPose> InterpolatePose(const Trajectory& trajectory, double t) {
  if (trajectory.empty() || t < trajectory.front().timestamp_s || t > trajectory.back().timestamp_s) return std::nullopt;
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                      [](const StampedPose& p, double time) { return p.timestamp_s < time; });
  if (after->timestamp_s == t) return *after;
  const StampedPose& p0 = *(after - 1);
  const StampedPose& p1 = *after;
  const double alpha = (t - p0.timestamp_s) / (p1.timestamp_s - p0.timestamp_s);
  StampedPose mid;
  mid.timestamp_s = t;
  mid.translation = (1.0 - alpha) * p0.translation + alpha * p1.translation;
  mid.rotation = p0.rotation.normalized().slerp(alpha, p1.rotation.normalized());
  return mid;
}

}  // namespace perceptbench::tum_internal
