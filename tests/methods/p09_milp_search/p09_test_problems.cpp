#include "tests/methods/p09_milp_search/p09_test_problems.h"

#include <cmath>
#include <random>
#include <vector>

namespace perceptbench::testing {

SearchProblem RandomSearchProblem(uint64_t seed, int num_objects, int viewpoints_per_object) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 20.0), radius(0.6, 1.5), bearing(0.0, 2.0 * M_PI);
  std::vector<double> x{10.0}, y{10.0};  // the start
  SearchProblem p;
  p.num_objects = num_objects;
  for (int o = 0; o < num_objects; ++o) {
    const double ox = coord(rng), oy = coord(rng);
    for (int j = 0; j < viewpoints_per_object; ++j) {
      const double r = radius(rng), b = bearing(rng);
      x.push_back(ox + r * std::cos(b));
      y.push_back(oy + r * std::sin(b));
      p.viewpoint_object.push_back(o);
    }
  }
  const size_t l = x.size();
  p.travel_s.resize(l * l);
  for (size_t a = 0; a < l; ++a) {
    for (size_t b = 0; b < l; ++b) p.travel_s[a * l + b] = std::hypot(x[a] - x[b], y[a] - y[b]) / 0.5;
  }
  p.recognition_s = 5.0;
  return p;
}

}  // namespace perceptbench::testing
