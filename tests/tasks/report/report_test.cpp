// The report files (tasks/report/report_data.hpp, report_html.hpp): written by dynopt run for
// musculoskeletal plants (and not when output.report is false), with every plot the model
// calls for, one animation frame per trajectory row, no external address; a sweep report
// links each point's report; the charting library may be missing (banner), the page's own
// script not.
#include "tasks/report/report_html.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "engine/study/study.hpp"
#include "tasks/register/register_all.hpp"
#include "tasks/report/report_data.hpp"
#include "tasks/report/report_kinematics.hpp"
#include "tasks/results/run_folder.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using namespace dynopt::tasks;
namespace fs = std::filesystem;
using nlohmann::ordered_json;

using dynopt::testing::slurp;
using dynopt::testing::TempDir;

namespace {

/// Sets an environment variable for the scope.
struct ScopedEnv {
  std::string name;
  std::optional<std::string> old;
  ScopedEnv(const char* n, const std::string& v) : name(n) {
    if (const char* o = std::getenv(n)) old = o;
    setenv(n, v.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old)
      setenv(name.c_str(), old->c_str(), 1);
    else
      unsetenv(name.c_str());
  }
};

const fs::path kModels = fs::path(DYNOPT_SOURCE_DIR) / "configs" / "models";

std::string planarTask(int intervals = 5) {
  return "name: stand\nplant:\n  type: musculoskeletal\n  model: " +
         (kModels / "planar_10dof_18mus.yaml").string() +
         "\n  reserve_coordinates: [\"pelvis_*\"]\n  reserve_optimal_force: 100\n"
         "problem:\n  time: { initial: 0.0, final: 0.3 }\n"
         "  costs: [ { type: control_effort, controls: \"e/*\" } ]\n"
         "transcription: { type: hermite_simpson, intervals: " +
         std::to_string(intervals) +
         " }\nsolver: { type: ipopt, hessian: limited_memory, max_iterations: 2 }\n";
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override { registerAll(reg); }
  RunOutcome run(const std::string& text, const fs::path& dir,
                 const std::vector<std::string>& sets = {}) {
    return dynopt::testing::runTaskText(reg, text, dir, sets,
                                        [this](const std::string& l) { log += l + "\n"; });
  }
  /// The JSON data inside a report.html.
  static ordered_json dataOf(const std::string& html) {
    const std::string open = "<script type=\"application/json\" id=\"dynopt-data\">";
    const size_t a = html.find(open), b = html.find("</script>", a);
    EXPECT_NE(a, std::string::npos);
    std::string j = html.substr(a + open.size(), b - a - open.size());
    for (size_t at = j.find("<\\/"); at != std::string::npos; at = j.find("<\\/", at))
      j.replace(at, 3, "</");
    return ordered_json::parse(j);
  }
  const ordered_json* plot(const ordered_json& d, const std::string& id) {
    for (const auto& p : d["plots"])
      if (p["id"] == id) return &p;
    return nullptr;
  }
  RegistrySet reg;
  std::string log;
};

}  // namespace

TEST_F(ReportTest, RunsOfMusculoskeletalPlantsWriteACompleteReport) {
  TempDir d;
  run(planarTask(), d.path / "r");
  const fs::path rep = d.path / "r" / "report.html";
  ASSERT_TRUE(fs::exists(rep)) << log;
  EXPECT_NE(log.find("report written to"), std::string::npos) << log;
  const std::string html = slurp(rep);
  // self-contained: no address in any src or href, no fetch allowed
  EXPECT_FALSE(std::regex_search(html, std::regex(R"((src|href)\s*=\s*["']?(https?:)?//)")));
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"),
            std::string::npos);
  const ordered_json j = dataOf(html);
  EXPECT_EQ(j["kind"], "run");
  EXPECT_EQ(j["summary"]["status"], "max_iterations");
  const int rows = static_cast<int>(j["time"].size());
  EXPECT_EQ(rows, 2 * 5 + 1);  // Hermite-Simpson: mesh points and midpoints
  // plots: the planar model has 10 coordinates (2 of them the pelvis translations), 18
  // muscles, contacts on both feet, reserves on the 3 pelvis coordinates
  const auto count = [&](const std::string& id) {
    const auto* p = plot(j, id);
    return p ? static_cast<int>((*p)["series"].size()) : -1;
  };
  EXPECT_EQ(count("coordinates_rotation") + count("coordinates_translation"), 10);
  EXPECT_EQ(count("coordinates_translation"), 2);  // pelvis_tx, pelvis_ty
  for (const char* id : {"excitations", "activations", "muscle_forces", "metabolic_muscles"})
    EXPECT_EQ(count(id), 18) << id;
  EXPECT_EQ(count("metabolic_terms"), 5);
  EXPECT_EQ(count("grf_right"), 3);
  EXPECT_EQ(count("grf_left"), 3);
  EXPECT_EQ(count("reserves"), 3);
  EXPECT_NEAR((*plot(j, "grf_right"))["body_weight_N"].get<double>(),
              j["mass_kg"].get<double>() * 9.80665, 1e-9);
  EXPECT_EQ((*plot(j, "coordinates_rotation"))["ylabel"], "angle (deg)");
  ASSERT_NE(plot(j, "excitation_heatmap"), nullptr);
  for (const auto& p : j["plots"])
    for (const auto& s : p.value("series", ordered_json::array()))
      EXPECT_EQ(static_cast<int>(s["data"].size()), rows) << p["id"] << " " << s["name"];
  // the animation: one frame per row, three numbers per point, forces per foot
  const auto& sk = j["skeleton"];
  ASSERT_EQ(static_cast<int>(sk["frames"].size()), rows);
  for (const auto& f : sk["frames"]) EXPECT_EQ(f.size(), 3 * sk["point_body"].size());
  EXPECT_EQ(sk["muscles"].size(), 18u);
  EXPECT_EQ(sk["contacts"].size(), 10u);
  EXPECT_EQ(sk["grf"].size(), 2u);
  EXPECT_EQ(static_cast<int>(sk["grf"][0]["force"].size()), rows);
  // degrees: the rotation series are the states times 180/pi (5 significant digits)
  const auto& rot = (*plot(j, "coordinates_rotation"))["series"][0];
  const RunFolder r = readRunFolder(d.path / "r", reg);
  const auto sn = r.plant->stateNames();
  const std::string qn = "q/" + rot["name"].get<std::string>();
  const int i = static_cast<int>(std::find(sn.begin(), sn.end(), qn) - sn.begin());
  ASSERT_LT(i, static_cast<int>(sn.size()));
  for (int k = 0; k < rows; ++k)
    EXPECT_NEAR(rot["data"][k].get<double>(), r.trajectory.states(k, i) * 180.0 / M_PI,
                1e-4 * (1.0 + std::abs(r.trajectory.states(k, i) * 180.0 / M_PI)));
}

TEST_F(ReportTest, OutputReportFalseAndOtherPlantsWriteNoReport) {
  TempDir d;
  run(planarTask(), d.path / "off", {"output.report=false"});
  EXPECT_FALSE(fs::exists(d.path / "off" / "report.html"));
  run(dynopt::testing::kDoubleIntegratorTask, d.path / "di");
  EXPECT_FALSE(fs::exists(d.path / "di" / "report.html"));
  // but dynopt report makes one for any plant: states and controls by unit
  const ReportOutcome o = writeReport(d.path / "di", d.path / "di.html", reg);
  EXPECT_EQ(o.file, d.path / "di.html");
  const ordered_json j = dataOf(slurp(d.path / "di.html"));
  ASSERT_EQ(j["plots"].size(), 3u);  // x (m), v (m/s), u (m/s^2)
  EXPECT_EQ(j["plots"][0]["ylabel"], "value (m)");
  EXPECT_EQ(j["plots"][0]["series"][0]["name"], "x");
  EXPECT_EQ(j["plots"][1]["series"][0]["name"], "v");
  EXPECT_EQ(j["plots"][2]["series"][0]["name"], "u");
  EXPECT_EQ(j["plots"][2]["title"], "Controls");
  EXPECT_FALSE(j.contains("skeleton"));
}

TEST_F(ReportTest, MissingChartsGiveABannerMissingPageScriptsAnError) {
  TempDir d;
  run(planarTask(), d.path / "r", {"output.report=false"});
  const fs::path web = fs::path(DYNOPT_SOURCE_DIR) / "web";
  fs::create_directories(d.path / "web");
  fs::copy_file(web / "report.js", d.path / "web" / "report.js");
  fs::copy_file(web / "report.css", d.path / "web" / "report.css");
  {
    ScopedEnv env("DYNOPT_WEB_DIR", (d.path / "web").string());
    const ReportOutcome o = writeReport(d.path / "r", {}, reg);
    ASSERT_EQ(o.warnings.size(), 1u);
    EXPECT_NE(o.warnings[0].find("uPlot was not found"), std::string::npos);
    const std::string html = slurp(d.path / "r" / "report.html");
    EXPECT_NE(dataOf(html).value("charts_missing", "").find("npm ci"), std::string::npos);
    EXPECT_EQ(html.find("uPlot 1."), std::string::npos);
  }
  {
    ScopedEnv env("DYNOPT_WEB_DIR", (d.path / "nothing").string());
    // the source tree's web/ is still found after the variable's folder
    EXPECT_NO_THROW(findWebAssets());
  }
  // without the page's own script no report can be written, and the message says where
  // it looked and what to set
  try {
    findWebAssetsIn({d.path / "nothing", d.path / "neither"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((d.path / "neither").string()), std::string::npos) << m;
    EXPECT_NE(m.find("DYNOPT_WEB_DIR"), std::string::npos) << m;
  }
  if (fs::exists(web / "node_modules" / "uplot")) {
    const WebAssets w = findWebAssets();
    EXPECT_TRUE(w.chart_missing.empty());
    EXPECT_EQ(w.chart_version, "1.6.32");  // the version pinned in web/package.json
  }
}

TEST_F(ReportTest, SweepReportsLinkThePointsReports) {
  TempDir d;
  const fs::path sw = d.path / "sweep";
  fs::create_directories(sw);
  run(planarTask(), sw / "p1", {"output.report=false"});
  run(planarTask(), sw / "p2");
  fs::create_directories(sw / "p3");
  std::ofstream(sw / "p3" / "summary.json") << R"({"status": "failed", "converged": false})";
  std::ofstream(sw / "table.json") << R"J({"axes": [{"key": "problem.time.final", "label": "T (s)",
    "values": ["0.3", "0.4", "0.5"]}], "points": [
    {"problem.time.final": 0.3, "result": "elsewhere/p1", "status": "max_iterations",
     "objective": 2.0},
    {"problem.time.final": 0.4, "result": "elsewhere/p2", "status": "max_iterations",
     "objective": 1.5},
    {"problem.time.final": 0.5, "result": "elsewhere/p3", "status": "failed",
     "objective": null}]})J";
  ASSERT_TRUE(isSweepFolder(sw));
  EXPECT_FALSE(isSweepFolder(sw / "p1"));
  const auto t2 = fs::last_write_time(sw / "p2" / "report.html");
  const ReportOutcome o = writeReport(sw, {}, reg);
  // p1 had no report: written now; p2's is current: kept; p3 failed: no link
  EXPECT_TRUE(fs::exists(sw / "p1" / "report.html"));
  EXPECT_EQ(fs::last_write_time(sw / "p2" / "report.html"), t2);
  const ordered_json j = dataOf(slurp(sw / "report.html"));
  EXPECT_EQ(j["kind"], "sweep");
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][0]["report"], "p1/report.html");
  EXPECT_EQ(j["points"][1]["report"], "p2/report.html");
  EXPECT_TRUE(j["points"][2]["report"].is_null());
  EXPECT_EQ(j["columns"], (ordered_json{"status", "objective"}));
  // a metrics file newer than a point's report makes it stale: rewritten, now with the metrics
  std::ofstream(sw / "p2" / "test_metrics.json") << R"({"height_m": 0.25})";
  fs::last_write_time(sw / "p2" / "test_metrics.json", t2 + std::chrono::seconds(5));
  writeReport(sw, {}, reg);
  EXPECT_GT(fs::last_write_time(sw / "p2" / "report.html"), t2);
  EXPECT_EQ(dataOf(slurp(sw / "p2" / "report.html"))["metrics"]["test_metrics.json"]["height_m"],
            0.25);
}

TEST(RoundSignificant, KeepsTheGivenDigits) {
  EXPECT_EQ(roundSignificant(0.123456789, 5), 0.12346);
  EXPECT_EQ(roundSignificant(-98765.4321, 3), -98800.0);
  EXPECT_EQ(roundSignificant(0.0, 5), 0.0);
  EXPECT_TRUE(std::isnan(roundSignificant(std::nan(""), 5)));
}
