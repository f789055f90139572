// Normals, region centres and the region vote of the p03 local-descriptor baselines (local_regions.h).
#include "methods/p03_lidar_templates/local_regions.h"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "datasets/core/check.h"
#include "datasets/core/rng.h"

namespace perceptbench::p03 {

Result<OrientedRegions> MakeOrientedRegions(const Cloud& segment, const std::string& method,
                                            const std::string& sample_id, double spacing_m, int normal_k,
                                            int max_keypoints, uint64_t seed) {
  const std::string context = method + ": sample \"" + sample_id + "\"";
  auto input = pcl::make_shared<Cloud>(segment);
  pcl::PointCloud<pcl::Normal> normals;
  {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(input);
    ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setKSearch(std::min<int>(normal_k, static_cast<int>(input->size())));
    ne.setViewPoint(0.0f, 0.0f, 0.0f);  // the sensor origin (segment in the sensor frame)
    ne.compute(normals);
  }
  OrientedRegions regions;
  regions.surface = pcl::make_shared<NormalCloud>();
  for (size_t i = 0; i < input->size() && i < normals.size(); ++i) {
    const auto& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
    pcl::PointNormal p;
    p.x = (*input)[i].x;
    p.y = (*input)[i].y;
    p.z = (*input)[i].z;
    p.normal_x = n.normal_x;
    p.normal_y = n.normal_y;
    p.normal_z = n.normal_z;
    p.curvature = n.curvature;
    regions.surface->push_back(p);
  }
  if (regions.surface->size() < 3) {
    return InvalidInput(context + ": empty_input: " + std::to_string(regions.surface->size()) +
                        " points with a defined normal (need >= 3)");
  }
  // Region centres: the real point nearest each voxel centroid (spacing_m apart).
  Cloud xyz;
  for (const auto& p : *regions.surface) xyz.push_back(pcl::PointXYZ(p.x, p.y, p.z));
  auto xyz_ptr = pcl::make_shared<Cloud>(xyz);
  Cloud centroids;
  {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(xyz_ptr);
    const float leaf = static_cast<float>(spacing_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(centroids);
  }
  PointIndex index(xyz_ptr);
  std::vector<int> chosen;
  for (const auto& c : centroids) {
    int j = 0;
    float sq = 0.0f;
    index.Nearest(c.x, c.y, c.z, &j, &sq);
    chosen.push_back(j);
  }
  if (chosen.empty()) chosen.push_back(0);
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  regions.subsampled = pcl::make_shared<NormalCloud>();
  for (const int j : chosen) regions.subsampled->push_back((*regions.surface)[j]);
  regions.keypoints.resize(regions.subsampled->size());
  for (size_t i = 0; i < regions.keypoints.size(); ++i) regions.keypoints[i] = static_cast<int>(i);
  if (max_keypoints > 0 && static_cast<int>(regions.keypoints.size()) > max_keypoints) {
    Rng rng(StreamSeed(seed, method, "keypoints"));
    std::shuffle(regions.keypoints.begin(), regions.keypoints.end(), rng);
    regions.keypoints.resize(static_cast<size_t>(max_keypoints));
    std::sort(regions.keypoints.begin(), regions.keypoints.end());
  }
  return regions;
}

void RegionVoteDatabase::Add(const std::string& label, std::vector<std::vector<float>> descriptors) {
  auto it = std::lower_bound(labels_.begin(), labels_.end(), label);
  if (it == labels_.end() || *it != label) {
    it = labels_.insert(it, label);
    for (Entry& e : entries_) {  // keep indices valid after the insertion
      if (e.label >= static_cast<int>(it - labels_.begin())) ++e.label;
    }
  }
  const int id = static_cast<int>(it - labels_.begin());
  for (auto& d : descriptors) entries_.push_back(Entry{id, std::move(d)});
}

std::vector<LabelScore> RegionVoteDatabase::Vote(const std::vector<std::vector<float>>& test, int k,
                                                 const Similarity& similarity) const {
  PB_CHECK(!entries_.empty() && !test.empty()) << "RegionVoteDatabase::Vote on empty input";
  const size_t kk = std::min<size_t>(static_cast<size_t>(std::max(k, 1)), entries_.size());
  std::vector<int> votes(labels_.size(), 0);
  std::vector<std::pair<double, int>> sims(entries_.size());  // (similarity, entry index)
  for (const auto& region : test) {
    for (size_t e = 0; e < entries_.size(); ++e) sims[e] = {similarity(region, entries_[e].descriptor), static_cast<int>(e)};
    // Most similar first; equal similarity: the earlier training region.
    std::partial_sort(sims.begin(), sims.begin() + kk, sims.end(), [](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first > b.first;
      return a.second < b.second;
    });
    std::vector<int> count(labels_.size(), 0);
    for (size_t r = 0; r < kk; ++r) ++count[entries_[sims[r].second].label];
    const int top = *std::max_element(count.begin(), count.end());
    for (size_t r = 0; r < kk; ++r) {  // the most similar region among the labels with the top count
      const int label = entries_[sims[r].second].label;
      if (count[label] == top) {
        ++votes[label];
        break;
      }
    }
  }
  std::vector<LabelScore> ranking;
  for (size_t l = 0; l < labels_.size(); ++l) {
    LabelScore s;
    s.label = labels_[l];
    s.score = static_cast<double>(votes[l]) / static_cast<double>(test.size());
    ranking.push_back(std::move(s));
  }
  std::stable_sort(ranking.begin(), ranking.end(), [](const LabelScore& a, const LabelScore& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.label < b.label;
  });
  return ranking;
}

double MedianDiagonal(const std::vector<Cloud::Ptr>& clouds) {
  std::vector<double> d;
  for (const auto& c : clouds) d.push_back(BoundingBoxDiagonal(*c));
  if (d.empty()) return 0.0;
  std::sort(d.begin(), d.end());
  const size_t n = d.size();
  return n % 2 == 1 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
}

}  // namespace perceptbench::p03
