/// \file report_html.cpp
#include "tasks/report/report_html.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/svg_plot.hpp"
#include "tasks/report/report_data.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace dynopt::tasks {

namespace {

bool readText(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

/// Candidate web/ folders, best first.
std::vector<fs::path> webCandidates() {
  std::vector<fs::path> c;
  if (const char* env = std::getenv("DYNOPT_WEB_DIR"); env && *env) c.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    c.push_back(exe.parent_path() / ".." / "web");
    c.push_back(exe.parent_path() / ".." / "share" / "dynopt" / "web");
  }
  // the source tree this file was compiled from: <src>/tasks/report/report_html.cpp
  const fs::path self(__FILE__);
  if (self.is_absolute()) c.push_back(self.parent_path().parent_path().parent_path() / "web");
  return c;
}

/// `</` inside inline scripts would end them; JSON allows `<\/`.
std::string scriptSafe(std::string s) {
  for (size_t at = s.find("</"); at != std::string::npos; at = s.find("</", at + 2))
    s.replace(at, 2, "<\\/");
  return s;
}

/// True if some file of the point folder is newer than its report.html.
bool reportStale(const fs::path& point) {
  std::error_code ec;
  const fs::path rep = point / "report.html";
  if (!fs::exists(rep, ec)) return true;
  const auto t = fs::last_write_time(rep, ec);
  for (const auto& e : fs::directory_iterator(point, ec)) {
    if (e.path().filename() == "report.html" || !e.is_regular_file()) continue;
    if (e.last_write_time(ec) > t) return true;
  }
  return false;
}

}  // namespace

WebAssets findWebAssets() { return findWebAssetsIn(webCandidates()); }

WebAssets findWebAssetsIn(const std::vector<fs::path>& candidates) {
  WebAssets w;
  std::string looked;
  for (const auto& d : candidates) {
    std::error_code ec;
    looked += (looked.empty() ? "" : ", ") + d.lexically_normal().string();
    if (!fs::is_regular_file(d / "report.js", ec)) continue;
    if (!readText(d / "report.js", w.page_js) || !readText(d / "report.css", w.page_css))
      throw InputError((d / "report.css").string() + ": cannot read the report's style sheet");
    w.dir = d.lexically_normal();
    break;
  }
  if (w.dir.empty())
    throw InputError("the report page (web/report.js) was not found (looked in " + looked +
                     "); set DYNOPT_WEB_DIR to the web/ folder of the dynopt sources");
  const fs::path up = w.dir / "node_modules" / "uplot";
  if (!readText(up / "dist" / "uPlot.iife.min.js", w.chart_js) ||
      !readText(up / "dist" / "uPlot.min.css", w.chart_css)) {
    w.chart_js.clear();
    w.chart_css.clear();
    w.chart_missing = "uPlot was not found in " + up.string() +
                      " (run scripts/setup.sh, or npm ci in " + w.dir.string() + ")";
    return w;
  }
  std::string pkg;
  if (readText(up / "package.json", pkg)) {
    try {
      w.chart_version = ordered_json::parse(pkg).value("version", std::string());
    } catch (const std::exception&) {
    }
  }
  return w;
}

std::string reportHtml(const ordered_json& data_in, const WebAssets& web) {
  ordered_json data = data_in;
  if (!web.chart_missing.empty()) data["charts_missing"] = web.chart_missing;
  if (!web.chart_version.empty()) data["charts"] = "uPlot " + web.chart_version;
  const std::string title = (data.value("kind", std::string()) == "sweep" ? "dynopt sweep: "
                                                                           : "dynopt: ") +
                            data.value("title", std::string("report"));
  std::string h;
  h.reserve(web.chart_js.size() + web.page_js.size() + (size_t{1} << 16));
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // no fetches of any kind: everything the page needs is in this file
  h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
       "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<meta name=\"generator\" content=\"dynopt " + xmlEscape(data.value("dynopt_version", "")) +
       (web.chart_version.empty() ? "" : ", uPlot " + xmlEscape(web.chart_version)) + "\">\n";
  h += "<title>" + xmlEscape(title) + "</title>\n";
  if (!web.chart_css.empty()) h += "<style>\n" + web.chart_css + "\n</style>\n";
  h += "<style>\n" + web.page_css + "\n</style>\n</head>\n<body>\n<div id=\"app\"></div>\n";
  h += "<script type=\"application/json\" id=\"dynopt-data\">" + scriptSafe(data.dump()) +
       "</script>\n";
  if (!web.chart_js.empty())
    h += "<script>/* uPlot " + web.chart_version + ", MIT licence, (c) Leon Sorokin */\n" +
         scriptSafe(web.chart_js) + "\n</script>\n";
  h += "<script>\n" + scriptSafe(web.page_js) + "\n</script>\n</body>\n</html>\n";
  return h;
}

ReportOutcome writeReport(const fs::path& dir, const fs::path& file_in, const RegistrySet& reg) {
  const WebAssets web = findWebAssets();
  ReportOutcome out;
  out.file = file_in.empty() ? dir / "report.html" : file_in;
  if (!web.chart_missing.empty()) out.warnings.push_back("charts left out: " + web.chart_missing);
  ordered_json data;
  if (isSweepFolder(dir)) {
    data = sweepReportData(dir, [&](const fs::path& point) -> fs::path {
      std::error_code ec;
      if (!fs::exists(point / "config.resolved.yaml", ec)) return {};  // failed or pending
      if (!reportStale(point)) return point / "report.html";
      try {
        const ordered_json d = runReportData(point, reg);
        writeFileAtomically(point / "report.html", reportHtml(d, web));
        return point / "report.html";
      } catch (const std::exception& e) {
        out.warnings.push_back(point.string() + ": no report (" + e.what() + ")");
        return {};
      }
    });
  } else {
    data = runReportData(dir, reg);
  }
  const std::string html = reportHtml(data, web);
  writeFileAtomically(out.file, html);
  out.bytes = html.size();
  return out;
}

}  // namespace dynopt::tasks
