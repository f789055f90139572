// report.html's gallery (issue 16 "Pictures"): thumbnails of the trials' pictures, worst first, each
// linking to its full-size image in the trial's artifact folder; and the links to the trials' logs of
// library console output. Families fill ExperimentReport::galleries (experiments/families/kit/
// overlay_picture.h draws the pictures); the runner fills ExperimentReport::trial_logs.
#pragma once

#include <string>
#include <vector>

#include "reports/result_model.h"

namespace perceptbench::reports {

/// Thumbnails a gallery shows at most; the rest are counted ("N more in artifacts/").
inline constexpr size_t kGalleryShown = 24;
/// Trial logs listed at most; the rest are counted.
inline constexpr size_t kTrialLogsShown = 200;

/// The gallery's items worst first: by badness, largest first; equal badness keeps the family's order.
std::vector<const GalleryItem*> WorstFirst(const Gallery& gallery);

/// The galleries as HTML: per gallery its title, the order and legend, and the first kGalleryShown
/// items of WorstFirst as thumbnails (<img src=thumbnail>) linking to the picture; "" without items.
std::string GallerySection(const std::vector<Gallery>& galleries);
/// The trial logs as a list of links (folded when long); "" without logs.
std::string TrialLogsSection(const std::vector<TrialLog>& logs);

}  // namespace perceptbench::reports
