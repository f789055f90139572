// The over-segmentation against the true masks (p07_cluster_purity.h).
#include "experiments/families/p07_odufinder/p07_cluster_purity.h"

#include <algorithm>
#include <map>

namespace perceptbench::experiments::p07 {

ClusterPurity MeasureClusterPurity(const std::vector<perceptbench::p07::PointUv>& uv, const std::vector<int>& cluster, int s_cluster,
                                   const MaskImage& mask, uint16_t first_product_id, int products) {
  ClusterPurity out;
  std::map<int, std::map<int, int>> on_product;  // cluster -> product index -> keypoints
  std::map<int, int> size;
  for (size_t i = 0; i < cluster.size() && i < uv.size(); ++i) {
    const int u = std::clamp(static_cast<int>(uv[i].u), 0, mask.width - 1);
    const int v = std::clamp(static_cast<int>(uv[i].v), 0, mask.height - 1);
    const int product = static_cast<int>(mask.at(u, v)) - first_product_id;
    ++size[cluster[i]];
    if (product >= 0 && product < products) ++on_product[cluster[i]][product];
  }
  std::vector<bool> covered(static_cast<size_t>(std::max(products, 0)), false);
  for (const auto& [c, n] : size) {
    if (n < s_cluster) continue;
    out.clustered += n;
    std::vector<int> counts;
    int best_product = -1, best = 0;
    for (const auto& [product, k] : on_product[c]) {
      counts.push_back(k);
      if (k > best) best = k, best_product = product;
    }
    std::sort(counts.rbegin(), counts.rend());
    out.majority += best;
    out.merged += counts.size() >= 2 && counts[1] >= kMergedShare * n;
    if (best_product >= 0 && best >= kCoveredPurity * n) covered[static_cast<size_t>(best_product)] = true;
  }
  out.covered = static_cast<int>(std::count(covered.begin(), covered.end(), true));
  return out;
}

}  // namespace perceptbench::experiments::p07
