// Figs. 9 and 11 of the "p04_edgelet_timing" report (budget mode, one clip per object): the gaps between frames with a
// correct detection of the clip's object (Fig. 9) and success and time against the clutter share (Fig. 11).
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/p04_edgelets/p04_timing_report.h"

namespace perceptbench::experiments::p04 {

using reports::Direction;
using reports::ResultRow;

/// Fig. 9: per clip object the gaps (in frames) between consecutive frames with a correct detection of it, and the
/// share of gaps of at most gap_within_frames ("found within 3 processed-frames from a previous correct detection").
Status AddGaps(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
               reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  const std::vector<int> edges = {1, 2, 3, 4, 6, 11};  // bins [1], [2], [3], [4, 5], [6, 10], [11, ...)
  reports::Table t{"fig9_gaps",
                   "Fig. 9: frames between consecutive correct detections of the clip's object",
                   {"library_objects", "frame_rate", "object", "frames", "frames_found", "gaps",
                    "within_" + std::to_string(p.gap_within_frames), "gap_1", "gap_2", "gap_3", "gap_4_5", "gap_6_10",
                    "gap_over_10"},
                   {}};
  for (int k : p.library_sizes) {
    const kit::RowRefs rows = WhereSize(ok, k);
    for (double rate : p.frame_rates) {
      double share_sum = 0;
      int share_n = 0;
      for (const std::string& object : p.clip_targets) {
        std::map<int, std::vector<int>> found_frames;  // seed -> frames, ascending
        int frames = 0;
        for (const ResultRow* r : kit::Where(rows, f.focus, object)) {
          PB_ASSIGN_OR_RETURN(const auto found, FocusFound(*r, 1000.0 / rate));
          ++frames;
          if (found.first) found_frames[int(f.seed.Get(*r).value_or(0))].push_back(int(f.frame.Get(*r).value_or(0)));
        }
        std::vector<int> hist(edges.size(), 0);
        int gaps = 0, within = 0, found = 0;
        for (auto& [seed, list] : found_frames) {
          std::sort(list.begin(), list.end());
          found += int(list.size());
          for (size_t i = 1; i < list.size(); ++i) {
            const int gap = list[i] - list[i - 1];
            ++gaps;
            within += gap <= p.gap_within_frames ? 1 : 0;
            size_t b = 0;
            while (b + 1 < edges.size() && gap >= edges[b + 1]) ++b;
            ++hist[b];
          }
        }
        std::vector<std::string> row = {std::to_string(k), RateLabel(rate), object, std::to_string(frames),
                                        std::to_string(found), std::to_string(gaps),
                                        gaps ? TimingNum(double(within) / gaps) : "-"};
        for (int h : hist) row.push_back(std::to_string(h));
        t.rows.push_back(std::move(row));
        // Always reported (NaN without a gap), so the paper's rows always find them.
        sink->AddTiming("gap_within/" + object + "/" + SizeLabel(k) + "/fps=" + RateLabel(rate),
                        gaps ? double(within) / gaps : NAN, Direction::kHigherIsBetter);
        if (gaps > 0) share_sum += double(within) / gaps, ++share_n;
      }
      sink->AddTiming("gap_within_mean/" + SizeLabel(k) + "/fps=" + RateLabel(rate), share_n ? share_sum / share_n : NAN,
                      Direction::kHigherIsBetter);
    }
  }
  report->tables.push_back(std::move(t));
  return Status::Ok();
}

/// Fig. 11: per clip object and clutter-share bin (0.1 wide) the frames, the share with a correct detection of the
/// object within the budget and the mean time to it; the claim on the frames of [clutter_claim_low, high).
Status AddClutter(const kit::RowRefs& ok, const P04TimingParams& p, kit::MetricSink* sink,
                  reports::ExperimentReport* report) {
  const P04TimingRows& f = TimingRows();
  reports::Table t{"fig11_clutter",
                   "Fig. 11: success and time to the first correct detection against the clutter share",
                   {"library_objects", "frame_rate", "object", "clutter_share", "frames", "found", "found_share",
                    "first_correct_ms_mean"},
                   {}};
  for (int k : p.library_sizes) {
    const kit::RowRefs rows = WhereSize(ok, k);
    for (double rate : p.frame_rates) {
      int claim_n = 0, claim_found = 0;
      for (const std::string& object : p.clip_targets) {
        std::vector<int> n(10, 0), found(10, 0);
        std::vector<double> ms(10, 0.0);
        for (const ResultRow* r : kit::Where(rows, f.focus, object)) {
          const double share = f.clutter_share.Get(*r).value_or(NAN);
          if (std::isnan(share)) continue;
          PB_ASSIGN_OR_RETURN(const auto outcome, FocusFound(*r, 1000.0 / rate));
          const size_t b = size_t(std::clamp(int(share * 10), 0, 9));
          ++n[b];
          if (outcome.first) ++found[b], ms[b] += outcome.second.value_or(0);
          if (share >= p.clutter_claim_low && share < p.clutter_claim_high) {
            ++claim_n;
            claim_found += outcome.first ? 1 : 0;
          }
        }
        for (size_t b = 0; b < n.size(); ++b) {
          if (n[b] == 0) continue;
          t.rows.push_back({std::to_string(k), RateLabel(rate), object, TimingNum(b / 10.0, 1) + "-" + TimingNum((b + 1) / 10.0, 1),
                            std::to_string(n[b]), std::to_string(found[b]), TimingNum(double(found[b]) / n[b]),
                            found[b] ? TimingNum(ms[b] / found[b], 1) : "-"});
        }
      }
      reports::Claim c;
      c.id = "clutter_up_to_" + TimingNum(p.clutter_claim_high * 100, 0) + "pct_" + SizeLabel(k).substr(8) + "_objects_" + RateLabel(rate) + "fps";
      c.statement = "Sec. IV-D, Fig. 11: 'the approach can tolerate clutter increased up to 70 % of the edge pixels' at 5 fps: "
                    "the object found in at least half of the frames whose clutter share is " +
                    TimingNum(p.clutter_claim_low, 2) + "-" + TimingNum(p.clutter_claim_high, 2) + " (our reading of 'tolerate')";
      c.unit = "share of frames";
      if (claim_n == 0) {
        c.evidence = "no frame with that clutter share";
        sink->AddTiming("found_share_at_clutter/" + SizeLabel(k) + "/fps=" + RateLabel(rate), NAN, Direction::kHigherIsBetter);
      } else {
        const evaluators::Interval ci = evaluators::WilsonInterval(claim_found, claim_n);
        c.verdict = kit::VerdictFromInterval(ci.low - 0.5, ci.high - 0.5, /*above=*/true);
        c.deciding_value = double(claim_found) / claim_n, c.interval_low = ci.low, c.interval_high = ci.high;
        c.evidence = std::to_string(claim_found) + " of " + std::to_string(claim_n) + " frames (Wilson 95 %)";
        sink->AddTiming("found_share_at_clutter/" + SizeLabel(k) + "/fps=" + RateLabel(rate), *c.deciding_value,
                        Direction::kHigherIsBetter);
      }
      report->claims.push_back(std::move(c));
    }
  }
  report->tables.push_back(std::move(t));
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p04
