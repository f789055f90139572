#include <algorithm>

#include "reports/gallery.h"
#include "reports/html_parts.h"

namespace perceptbench::reports {

using html::H;

std::vector<const GalleryItem*> WorstFirst(const Gallery& gallery) {
  std::vector<const GalleryItem*> items;
  for (const GalleryItem& item : gallery.items) items.push_back(&item);
  std::stable_sort(items.begin(), items.end(),
                   [](const GalleryItem* a, const GalleryItem* b) { return a->badness > b->badness; });
  return items;
}

namespace {

std::string Thumbnail(const GalleryItem& item) {
  std::string b = "<figure class=\"thumb\"><a href=\"" + H(item.picture) + "\"><img alt=\"" + H(item.title) +
                  "\" src=\"" + H(item.thumbnail) + "\"></a><figcaption><b>" + H(item.title) +
                  "</b>";
  if (!item.caption.empty()) b += "<br>" + H(item.caption);
  return b + "</figcaption></figure>\n";
}

}  // namespace

std::string GallerySection(const std::vector<Gallery>& galleries) {
  std::string b;
  for (const Gallery& g : galleries) {
    if (g.items.empty()) continue;
    b += "<h3 id=\"gallery-" + H(g.id) + "\">" + H(g.title.empty() ? g.id : g.title) + "</h3>\n";
    b += "<p class=\"meta\">Order: " + H(g.order) + ". Each picture links to its full-size image.</p>\n";
    if (!g.legend.empty()) b += "<p class=\"meta\">" + H(g.legend) + "</p>\n";
    b += "<div class=\"gallery\">\n";
    const std::vector<const GalleryItem*> items = WorstFirst(g);
    for (size_t i = 0; i < items.size() && i < kGalleryShown; ++i) b += Thumbnail(*items[i]);
    b += "</div>\n";
    if (items.size() > kGalleryShown) {
      b += "<p class=\"meta\">" + std::to_string(items.size() - kGalleryShown) +
           " more in <code>artifacts/</code> (the rows' picture column names each).</p>\n";
    }
  }
  if (b.empty()) return "";
  return "<h2 id=\"gallery\">Gallery</h2>\n" + b;
}

std::string TrialLogsSection(const std::vector<TrialLog>& logs) {
  if (logs.empty()) return "";
  std::string list = "<ul class=\"trial-logs\">\n";
  for (size_t i = 0; i < logs.size() && i < kTrialLogsShown; ++i) {
    list += "<li><a href=\"" + H(logs[i].path) + "\"><code>" + H(logs[i].trial_id) + "</code></a></li>\n";
  }
  list += "</ul>\n";
  if (logs.size() > kTrialLogsShown) {
    list += "<p class=\"meta\">" + std::to_string(logs.size() - kTrialLogsShown) +
            " more: <code>artifacts/&lt;trial&gt;/log.txt</code>.</p>\n";
  }
  return html::MaybeFolded("Trial logs <small>(library console output of " + std::to_string(logs.size()) +
                               " trial(s): PCL, VTK)</small>",
                           list, logs.size());
}

}  // namespace perceptbench::reports
