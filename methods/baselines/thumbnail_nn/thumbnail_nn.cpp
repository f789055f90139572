#include "methods/baselines/thumbnail_nn/thumbnail_nn.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "datasets/core/params_codec.h"

namespace perceptbench {

Status ThumbnailNnParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("width", width, 1, 4096));
  PB_RETURN_IF_ERROR(params::RequireInRange("height", height, 1, 4096));
  return Status::Ok();
}

Result<std::vector<float>> GreyThumbnail(const RgbImage& rgb, const ThumbnailNnParams& p) {
  if (rgb.empty()) return InvalidInput("no rgb image");
  if (rgb.channels != 3) return InvalidInput("rgb has " + std::to_string(rgb.channels) + " channels, not 3");
  if (rgb.width < p.width || rgb.height < p.height) {
    return InvalidInput("rgb is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                        ", smaller than the " + std::to_string(p.width) + "x" + std::to_string(p.height) + " thumbnail");
  }
  std::vector<double> sum(size_t(p.width) * p.height, 0.0);
  std::vector<int> count(sum.size(), 0);
  for (int v = 0; v < rgb.height; ++v) {
    const int ty = std::min(p.height - 1, int((v + 0.5) * p.height / rgb.height));
    for (int u = 0; u < rgb.width; ++u) {
      const int tx = std::min(p.width - 1, int((u + 0.5) * p.width / rgb.width));
      const size_t i = size_t(ty) * p.width + tx;
      sum[i] += (double(rgb.at(u, v, 0)) + rgb.at(u, v, 1) + rgb.at(u, v, 2)) / (3.0 * 255.0);
      ++count[i];
    }
  }
  std::vector<double> cells(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) cells[i] = sum[i] / count[i];
  if (p.normalize) {
    double mean = 0.0;
    for (double c : cells) mean += c;
    mean /= double(cells.size());
    double norm = 0.0;
    for (double& c : cells) {
      c -= mean;
      norm += c * c;
    }
    norm = std::sqrt(norm);
    if (!(norm > 1e-9)) return InvalidInput("the image is uniform (no contrast to normalise)");
    for (double& c : cells) c /= norm;
  }
  return std::vector<float>(cells.begin(), cells.end());
}

Result<std::unique_ptr<PlaceRecognizer>> ThumbnailNn::Create(const nlohmann::json& params_json) {
  return params::CreateMethod<PlaceRecognizer, ThumbnailNn, ThumbnailNnParams>(params_json);
}

ThumbnailNn::ThumbnailNn(const ThumbnailNnParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json ThumbnailNn::ParamsJson() const { return params::ToJson(params_); }

Status ThumbnailNn::Begin(const PlaceRecognitionSetup&) {
  database_.clear();
  begun_ = true;
  return Status::Ok();
}

Status ThumbnailNn::AddDatabase(const SequenceFrame& frame, const std::string& id) {
  const std::string context = std::string(kName) + ": database frame \"" + id + "\"";
  if (!begun_) return InvalidInput(context + ": AddDatabase before Begin");
  if (id.empty()) return InvalidInput(std::string(kName) + ": database frame " + std::to_string(frame.index) + " has an empty id");
  if (database_.count(id) > 0) return InvalidInput(context + ": duplicate id");
  Result<std::vector<float>> thumbnail = GreyThumbnail(frame.rgb, params_);
  if (!thumbnail.ok()) return thumbnail.status().WithContext(context);
  database_.emplace(id, std::move(thumbnail).value());
  return Status::Ok();
}

PlaceQueryResult ThumbnailNn::Query(const SequenceFrame& frame) {
  PlaceQueryResult result;
  const std::string context = std::string(kName) + ": query frame " + std::to_string(frame.index);
  if (!begun_ || database_.empty()) {
    result.status = InvalidInput(context + ": the database is empty");
    return result;
  }
  ScopedStageTimer descriptor_timer(&result.times, "descriptor");
  Result<std::vector<float>> query = GreyThumbnail(frame.rgb, params_);
  descriptor_timer.Stop();
  if (!query.ok()) {
    result.status = query.status().WithContext(context);
    return result;
  }
  ScopedStageTimer search_timer(&result.times, "search");
  for (const auto& [id, thumbnail] : database_) {  // id order: ties stay in ascending id order
    double d2 = 0.0;
    for (size_t i = 0; i < thumbnail.size(); ++i) {
      const double d = double(thumbnail[i]) - query.value()[i];
      d2 += d * d;
    }
    result.ranking.push_back({id, -std::sqrt(d2)});
  }
  std::stable_sort(result.ranking.begin(), result.ranking.end(),
                   [](const PlaceMatch& a, const PlaceMatch& b) { return a.score > b.score; });
  return result;
}

}  // namespace perceptbench
