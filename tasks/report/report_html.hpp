#pragma once
/// \file report_html.hpp
/// `report.html`: one self-contained page (scripts, styles and data inline; no network access
/// when opened, enforced by a Content-Security-Policy that allows no fetches) rendered in the
/// browser by the project's web/report.js from the data of report_data.hpp, with the uPlot
/// charting library inlined.
///
/// **Where the web files come from** (`findWebAssets`): the folder `web/` of the source tree
/// (web/report.js, web/report.css, and uPlot under web/node_modules/uplot/dist/, installed by
/// `npm ci` in scripts/setup.sh). It is looked for in `$DYNOPT_WEB_DIR`, next to the executable
/// (`<exe dir>/../web`, `<exe dir>/../share/dynopt/web`) and in the source tree the program was
/// compiled from. Without report.js/report.css no report can be written (InputError naming
/// the places looked in); without uPlot the report is still written, with the summary and
/// the animation, a banner in place of the charts and a warning on stderr.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/config/registry.hpp"

namespace dynopt::tasks {

struct WebAssets {
  std::filesystem::path dir;        ///< the web/ folder used
  std::string page_js, page_css;    ///< web/report.js, web/report.css
  std::string chart_js, chart_css;  ///< uPlot (empty when missing)
  std::string chart_version;        ///< uPlot's package version ("" when missing)
  std::string chart_missing;        ///< why uPlot is missing (empty when present)
};

/// Finds and reads the web files (see the file comment). \throws InputError when report.js
/// or report.css cannot be found
WebAssets findWebAssets();
/// The same over the given candidate folders only (tests).
WebAssets findWebAssetsIn(const std::vector<std::filesystem::path>& candidates);

/// The page for report data (report_data.hpp).
std::string reportHtml(const nlohmann::ordered_json& data, const WebAssets& web);

struct ReportOutcome {
  std::filesystem::path file;
  size_t bytes = 0;
  std::vector<std::string> warnings;  ///< e.g. charts missing, a sweep point without report
};

/// Writes the report of a run folder or a sweep folder (report_data.hpp) to `file` (empty:
/// DIR/report.html) atomically. For a sweep, each finished point's report.html is written
/// first when it is missing or older than a file of its folder (e.g. a metrics file added by
/// the sweep's post command). \throws InputError
ReportOutcome writeReport(const std::filesystem::path& dir, const std::filesystem::path& file,
                          const RegistrySet& reg);

}  // namespace dynopt::tasks
