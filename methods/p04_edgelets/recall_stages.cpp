#include "methods/p04_edgelets/recall_stages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"
#include "methods/p04_edgelets/constellation.h"

namespace perceptbench::p04 {

RecallStages& RecallStages::operator+=(const RecallStages& o) {
  view_edgelets += o.view_edgelets, twins += o.twins;
  constellations += o.constellations, all_twins += o.all_twins, on_path += o.on_path, same_key += o.same_key;
  crowded += o.crowded;
  instance_pairs += o.instance_pairs, pairs_tried += o.pairs_tried, pairs_on_instance += o.pairs_on_instance;
  prefix_3 += o.prefix_3, prefix_4 += o.prefix_4, full_on_instance += o.full_on_instance;
  verified_right += o.verified_right, accepted_right += o.accepted_right;
  return *this;
}

namespace {

// Per view edgelet its twin in `test` (the nearest by position among those within twin_px and twin_rad of
// the mapped edgelet), or -1.
std::vector<int> Twins(const std::vector<Edgelet>& view, const std::vector<Edgelet>& test, const Affine& H,
                       double twin_px, double twin_rad) {
  std::vector<int> twin(view.size(), -1);
  for (size_t i = 0; i < view.size(); ++i) {
    const Edgelet m = H.Map(view[i]);
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < test.size(); ++j) {
      const double d = std::hypot(test[j].x - m.x, test[j].y - m.y);
      if (d < twin_px && d < best && std::abs(WrapHalfPi(test[j].ori - m.ori)) < twin_rad) best = d, twin[i] = int(j);
    }
  }
  return twin;
}

// The box of `outline` mapped by H (x0, y0, x1, y1).
std::array<double, 4> MappedBox(const std::vector<std::array<double, 2>>& outline, const Affine& H) {
  std::array<double, 4> b = {1e300, 1e300, -1e300, -1e300};
  for (const auto& p : outline) {
    const Edgelet q = H.Map({p[0], p[1], 0});
    b[0] = std::min(b[0], q.x), b[1] = std::min(b[1], q.y), b[2] = std::max(b[2], q.x), b[3] = std::max(b[3], q.y);
  }
  return b;
}

double Iou(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double w = std::min(a[2], b[2]) - std::max(a[0], b[0]), h = std::min(a[3], b[3]) - std::max(a[1], b[1]);
  if (w <= 0 || h <= 0) return 0;
  const double u = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - w * h;
  return u > 0 ? w * h / u : 0;
}

}  // namespace

RecallStages MeasureRecallStages(const EdgeletDetector& detector, const std::vector<Edgelet>& test,
                                 const InstanceTruth& truth, const SearchTrace& trace, double twin_px,
                                 double twin_rad) {
  const std::vector<ViewModel>& views = detector.Views();
  PB_CHECK(truth.view >= 0 && truth.view < int(views.size()));
  const ViewModel& view = views[size_t(truth.view)];
  const SearchSettings settings = detector.Params().Search();
  const KeyCodec codec(settings.phi_bin_rad, settings.log_delta_bin);
  RecallStages s;
  const std::vector<int> twin = Twins(view.edgelets, test, truth.H, twin_px, twin_rad);
  std::vector<char> on_instance(test.size(), 0);
  s.view_edgelets = int64_t(view.edgelets.size());
  for (int t : twin) {
    if (t >= 0) ++s.twins, on_instance[size_t(t)] = 1;
  }
  for (const PathLibrary& lib : detector.Libraries()) {
    const int n = lib.path.size();
    for (const auto& [key, entries] : lib.table) {
      for (const LibraryEntry& entry : entries) {
        if (entry.view != truth.view) continue;
        ++s.constellations;
        std::vector<int> chain;
        for (int q = 0; q < n; ++q) chain.push_back(twin[size_t(lib.TupleOf(entry)[q])]);
        if (std::count(chain.begin(), chain.end(), -1) > 0) continue;
        ++s.all_twins;
        if (!FollowsPath(test, chain, lib.path, settings.eps, settings.min_step_px)) continue;
        ++s.on_path;
        const std::vector<uint64_t> keys = ChainKeys(test, chain, lib, codec, settings.bin_margin);
        if (!std::binary_search(keys.begin(), keys.end(), key)) continue;
        ++s.same_key;
        size_t held = 0;
        for (uint64_t k : keys) held += lib.table.at(k).size();
        s.crowded += held > size_t(settings.max_entries_per_key);
      }
    }
  }
  const std::vector<char> none(test.size(), 0);
  for (const PathLibrary& lib : detector.Libraries()) {
    for (size_t i = 0; i < test.size(); ++i) {
      if (!on_instance[i]) continue;
      for (int j : WedgeCandidates(test, int(i), test[i].ori + lib.path.angles[0], settings.eps, settings.min_step_px,
                                   /*both_ways=*/true, none)) {
        s.instance_pairs += on_instance[size_t(j)];
      }
    }
  }
  for (const TriedPair& p : trace.pairs) {
    ++s.pairs_tried;
    if (!on_instance[size_t(p.tuple[0])] || !on_instance[size_t(p.tuple[1])]) continue;
    ++s.pairs_on_instance;
    int reached = 0;  // accepted leading edgelets, all on the instance
    while (reached < p.accepted && on_instance[size_t(p.tuple[size_t(reached)])]) ++reached;
    s.prefix_3 += reached >= 3;
    s.prefix_4 += reached >= 4;
    s.full_on_instance += reached == detector.Libraries()[size_t(p.path)].path.size();
  }
  const std::array<double, 4> true_box = MappedBox(view.outline, truth.H);
  for (const VerifiedCandidate& c : trace.candidates) {
    if (views[size_t(c.view)].label != view.label) continue;
    if (Iou(MappedBox(views[size_t(c.view)].outline, c.H), true_box) < 0.5) continue;
    ++s.verified_right;
    s.accepted_right += c.cost < settings.alpha;
  }
  return s;
}

std::vector<std::pair<std::string, int64_t>> StageValues(const RecallStages& s) {
  return {{"view_edgelets", s.view_edgelets}, {"twins", s.twins}, {"constellations", s.constellations},
          {"all_twins", s.all_twins}, {"on_path", s.on_path}, {"same_key", s.same_key}, {"crowded", s.crowded},
          {"instance_pairs", s.instance_pairs}, {"pairs_tried", s.pairs_tried},
          {"pairs_on_instance", s.pairs_on_instance}, {"prefix_3", s.prefix_3}, {"prefix_4", s.prefix_4},
          {"full_on_instance", s.full_on_instance}, {"verified_right", s.verified_right},
          {"accepted_right", s.accepted_right}};
}

std::string FormatStages(const RecallStages& s) {
  std::string out;
  for (const auto& [name, value] : StageValues(s)) out += (out.empty() ? "" : " ") + name + "=" + std::to_string(value);
  return out;
}

}  // namespace perceptbench::p04
