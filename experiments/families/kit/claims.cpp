#include "experiments/families/kit/claims.h"

#include "experiments/evaluators/proportion_intervals.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::kit {

reports::ClaimVerdict VerdictFromInterval(double low, double high, bool above) {
  if (above ? low > 0 : high < 0) return reports::ClaimVerdict::kConfirmed;
  if (above ? high < 0 : low > 0) return reports::ClaimVerdict::kRefuted;
  return reports::ClaimVerdict::kInconclusive;
}

reports::Claim ClaimHigherProportion(const std::string& id, const std::string& statement, const Proportion& a,
                                     const Proportion& b) {
  const evaluators::Interval d = evaluators::NewcombeDifferenceInterval(a.successes, a.n, b.successes, b.n);
  const double pa = a.n > 0 ? double(a.successes) / a.n : 0.0, pb = b.n > 0 ? double(b.successes) / b.n : 0.0;
  reports::Claim c;
  c.id = id;
  c.statement = statement;
  c.deciding_value = 100.0 * (pa - pb);
  c.interval_low = 100.0 * d.low;
  c.interval_high = 100.0 * d.high;
  c.unit = "points";
  c.verdict = VerdictFromInterval(d.low, d.high, true);
  c.evidence = a.name + " " + std::to_string(a.successes) + "/" + std::to_string(a.n) + " vs " + b.name + " " +
               std::to_string(b.successes) + "/" + std::to_string(b.n) + ": difference " +
               reports::FormatFixed(*c.deciding_value, 1) + " points, 95 % interval [" +
               reports::FormatFixed(*c.interval_low, 1) + ", " + reports::FormatFixed(*c.interval_high, 1) + "]";
  return c;
}

reports::Claim ClaimMeanDifference(const std::string& id, const std::string& statement, const Mean& a, const Mean& b,
                                   bool higher, const std::string& unit) {
  reports::Claim c;
  c.id = id;
  c.statement = statement;
  c.deciding_value = a.summary.mean - b.summary.mean;
  c.unit = unit;
  const auto people = [](double v) { return reports::FormatForPeople(v); };
  if (a.summary.n < 2 || b.summary.n < 2) {
    // One sample on a side has no spread to estimate: no interval, and no verdict but inconclusive.
    c.verdict = reports::ClaimVerdict::kInconclusive;
    c.evidence = a.name + " " + people(a.summary.mean) + " (n " + std::to_string(a.summary.n) + ") vs " + b.name +
                 " " + people(b.summary.mean) + " (n " + std::to_string(b.summary.n) + "): difference " +
                 people(*c.deciding_value) + " " + unit + "; no interval with fewer than 2 samples a side";
    return c;
  }
  const evaluators::Interval d = evaluators::MeanDifferenceInterval(a.summary.mean, a.summary.sd, int(a.summary.n),
                                                                    b.summary.mean, b.summary.sd, int(b.summary.n));
  c.interval_low = d.low;
  c.interval_high = d.high;
  c.verdict = VerdictFromInterval(d.low, d.high, higher);
  // Evidence is text for people (the page); deciding_value and the interval keep full precision.
  c.evidence = a.name + " " + people(a.summary.mean) + " (n " + std::to_string(a.summary.n) + ") vs " + b.name + " " +
               people(b.summary.mean) + " (n " + std::to_string(b.summary.n) + "): difference " +
               people(*c.deciding_value) + " " + unit + ", 95 % interval [" + people(d.low) + ", " +
               people(d.high) + "]";
  return c;
}

}  // namespace perceptbench::experiments::kit
