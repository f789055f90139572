// The chart library (Vega, Vega-Lite, vega-embed; pinned in reports/assets/package-lock.json), embedded
// into pb_reports at build time so report.html opens offline from both the build tree and an install.
// reports/embed_chart_assets.cmake generates the definition from reports/assets/node_modules; when the
// npm packages were not installed at build time, `available` is false and reports say so in place of
// the charts (run `npm ci` in reports/assets, or scripts/setup.sh, and rebuild).
#pragma once

#include <string_view>

namespace perceptbench::reports {

struct ChartAssets {
  bool available = false;
  std::string_view vega_js;        // vega/build/vega.min.js (UMD: window.vega)
  std::string_view vega_lite_js;   // vega-lite/build/vega-lite.min.js (window.vegaLite)
  std::string_view vega_embed_js;  // vega-embed/build/vega-embed.min.js (window.vegaEmbed)
  std::string_view versions;       // "vega 6.4.0, vega-lite 6.5.0, vega-embed 7.3.0"
};

const ChartAssets& EmbeddedChartAssets();

}  // namespace perceptbench::reports
