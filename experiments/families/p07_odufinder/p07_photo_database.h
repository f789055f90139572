// A p07_database database from the user's own photos instead of rendered products (p07_database.h,
// `photos:`): an image folder in the common one-folder-per-object layout,
//   <dir>/<object label>/<any name>.png|.jpg|.jpeg|.bmp|.ppm|.tif|.tiff
// every image of a sub-folder a document of that object (a catalogue photo, a view), and optionally a
// second folder of query photos in the same layout. Labels are the sub-folder names; objects and images
// are taken in name order, so a database does not depend on the file system's listing order. Photos
// are used at their own size unless `max_side_px` downscales them (Eq. 1's clustering radii are in
// pixels of the paper's 640 x 480 images).
// An image that does not decode is left out of the build, named in the row's message and on stderr; the
// build goes on without it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/core/stop_token.h"
#include "experiments/families/p07_odufinder/p07_database.h"

namespace perceptbench::experiments::p07 {

/// The listed files of a photo folder (nothing decoded yet).
struct PhotoFolder {
  std::string dir;                              // the folder read (resolved)
  std::vector<std::string> labels;              // sub-folder names, sorted
  std::vector<std::vector<std::string>> files;  // files[i]: label i's image files (full paths), sorted
  size_t images() const;
};

/// Lists `path` (absolute, or relative to the data root: datasets/core/data_root.h). NotFound naming the
/// path when it is not a folder; InvalidInput when it has no object sub-folder with an image, or a
/// sub-folder has no image. Files with other extensions, and names starting with a dot, are ignored.
Result<PhotoFolder> ListPhotoFolder(const std::string& path);

/// `db`'s photos (db.photos, non-null) decoded and described by `detector`; with db.photo_queries, those
/// too (every query photo). Added objects: db.added_objects labels spread evenly over the label order.
/// Undecodable images are skipped (BuiltDatabase::skipped). Stops on `stop`.
Result<BuiltDatabase> BuildPhotoDatabase(const DatabaseSpec& db, const LocalFeatureDetector& detector,
                                         const StopToken& stop, uint64_t seed);

}  // namespace perceptbench::experiments::p07
