// The user's photo folders as p07 databases (p07_photo_database.h).
#include "experiments/families/p07_odufinder/p07_photo_database.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "datasets/core/data_root.h"
#include "datasets/core/rng.h"
#include "datasets/image_png.h"
#include "renderers/sensors/camera_effects.h"

namespace perceptbench::experiments::p07 {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* known : {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".tif", ".tiff"}) {
    if (ext == known) return true;
  }
  return false;
}

/// One photo decoded and described; an undecodable one gives its reason in *skipped (and no features).
Result<std::shared_ptr<const LocalFeatures>> DescribePhoto(const std::string& path, const std::string& id,
                                                           const LocalFeatureDetector& detector, int max_side_px,
                                                           uint64_t seed, double* read_ms, double* sift_ms,
                                                           std::string* skipped) {
  const auto t_read = Clock::now();
  Result<RgbImage> rgb = ReadRgbImageFile(path);
  *read_ms += MsSince(t_read);
  if (!rgb.ok()) {
    *skipped = rgb.status().message();
    return std::shared_ptr<const LocalFeatures>();
  }
  Sample s;
  s.id = id;
  s.rgb = std::move(rgb).value();
  const int longer = std::max(s.rgb.width, s.rgb.height);
  if (max_side_px > 0 && longer > max_side_px) s.rgb = Downscaled(s.rgb, double(max_side_px) / longer);
  s.seed = StreamSeed(seed, id, "method");
  const auto t_sift = Clock::now();
  LocalFeatureResult r = detector.Detect(s);
  *sift_ms += MsSince(t_sift);
  if (!r.status.ok()) return r.status.WithContext(path);
  return std::move(r.features);
}

}  // namespace

size_t PhotoFolder::images() const {
  size_t n = 0;
  for (const auto& f : files) n += f.size();
  return n;
}

Result<PhotoFolder> ListPhotoFolder(const std::string& path) {
  std::string resolved = path;
  if (!fs::path(path).is_absolute()) {
    PB_ASSIGN_OR_RETURN(resolved, FindDataPath(path));
  }
  std::error_code ec;
  if (!fs::is_directory(resolved, ec)) return NotFound(resolved + ": not a folder");
  PhotoFolder folder;
  folder.dir = resolved;
  // Entries whose names start with a dot (".thumbnails", editors' files) are not objects or photos.
  const auto list = [&](const fs::path& dir, bool want_directories, std::vector<fs::path>* out) -> Status {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename().string().rfind('.', 0) == 0) continue;
      std::error_code type_ec;
      const bool wanted = want_directories ? it->is_directory(type_ec) : it->is_regular_file(type_ec) && IsImageFile(it->path());
      if (wanted && !type_ec) out->push_back(it->path());
    }
    if (ec) return IoError(dir.string() + ": cannot list: " + ec.message());
    std::sort(out->begin(), out->end());
    return Status::Ok();
  };
  std::vector<fs::path> subs;
  PB_RETURN_IF_ERROR(list(resolved, true, &subs));
  for (const fs::path& sub : subs) {
    std::vector<fs::path> paths;
    PB_RETURN_IF_ERROR(list(sub, false, &paths));
    std::vector<std::string> files;
    for (const fs::path& path : paths) files.push_back(path.string());
    if (files.empty()) return InvalidInput(sub.string() + ": an object folder without images (png, jpg, bmp, ppm, tif)");
    folder.labels.push_back(sub.filename().string());
    folder.files.push_back(std::move(files));
  }
  if (folder.labels.empty()) {
    return InvalidInput(resolved + ": no object folders (expected <folder>/<object label>/<image files>)");
  }
  return folder;
}

Result<BuiltDatabase> BuildPhotoDatabase(const DatabaseSpec& db, const LocalFeatureDetector& detector,
                                         const StopToken& stop, uint64_t seed) {
  PB_CHECK(db.photos != nullptr);
  const PhotoFolder& photos = *db.photos;
  BuiltDatabase built;
  built.objects = static_cast<int>(photos.labels.size());
  const std::vector<bool> added =
      db.added_objects > 0 ? EvenlySpread(built.objects, db.added_objects) : std::vector<bool>(built.objects, false);
  const auto skip = [&](const std::string& reason) {
    std::fprintf(stderr, "warning: p07_database '%s': left out: %s\n", db.name.c_str(), reason.c_str());
    built.skipped.push_back(reason);
  };
  for (size_t i = 0; i < photos.labels.size(); ++i) {
    built.added_objects += added[i];
    for (const std::string& file : photos.files[i]) {
      PB_RETURN_IF_ERROR(stop.Check("building the p07 photo database"));
      const std::string id = "photo/" + db.name + "/" + photos.labels[i] + "/" + fs::path(file).filename().string();
      std::string skipped;
      PB_ASSIGN_OR_RETURN(std::shared_ptr<const LocalFeatures> f,
                          DescribePhoto(file, id, detector, db.photo_max_side_px, seed, &built.render_ms, &built.sift_ms, &skipped));
      if (!skipped.empty()) {
        skip(skipped);
        continue;
      }
      built.features += double(f->size());
      built.documents.push_back({photos.labels[i], id, std::move(f)});
      built.document_added.push_back(added[i]);
    }
  }
  if (db.photo_queries != nullptr) {
    const PhotoFolder& queries = *db.photo_queries;
    for (size_t i = 0; i < queries.labels.size(); ++i) {
      // Every query label is a database label (checked when the file is read).
      const auto known = std::find(photos.labels.begin(), photos.labels.end(), queries.labels[i]);
      const bool is_added = known != photos.labels.end() && added[size_t(known - photos.labels.begin())];
      for (const std::string& file : queries.files[i]) {
        PB_RETURN_IF_ERROR(stop.Check("describing the p07 query photos"));
        QueryImage q;
        q.id = "photo_query/" + db.name + "/" + queries.labels[i] + "/" + fs::path(file).filename().string();
        q.label = queries.labels[i];
        q.added = is_added;
        double read_ms = 0;
        std::string skipped;
        PB_ASSIGN_OR_RETURN(q.features, DescribePhoto(file, q.id, detector, db.photo_max_side_px, seed, &read_ms, &q.sift_ms, &skipped));
        built.render_ms += read_ms;
        if (!skipped.empty()) {
          skip(skipped);
          continue;
        }
        built.queries.push_back(std::move(q));
      }
    }
  }
  if (built.documents.empty()) return InvalidInput(photos.dir + ": no database image could be read");
  return built;
}

}  // namespace perceptbench::experiments::p07
