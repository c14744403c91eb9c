// Hypo/hyperspeech map of a rate sweep (speech/jaw/rate_map.hpp) on a synthetic sweep folder:
// per-A minima of energy per cycle, per-f largest A within a power budget (net and with the
// floor), unconverged points left out, the SVG and JSON written; bad folders refused.
#include "speech/jaw/rate_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/error.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A sweep folder over f = 1..4 Hz x A = 5, 10 mm with E(f, A) = A_mm (0.01 + 0.002 (f -
/// 2.5)^2) J (+1e-6 J at 3 Hz, so that 2 Hz is the least), the point 4 Hz, 10 mm unconverged;
/// floor power 0.2 W.
void makeSweep(const fs::path& d) {
  json table = {{"axes",
                 {{{"key", "problem.time.final"}, {"label", "f (Hz)"},
                   {"values", {"1", "2", "3", "4"}}},
                  {{"key", "problem.point_constraints[1].amplitude"}, {"label", "A (m)"},
                   {"values", {"0.005", "0.010"}}}}},
                {"points", json::array()}};
  for (int a = 0; a < 2; ++a)
    for (int f = 1; f <= 4; ++f) {
      const double amp = a == 0 ? 0.005 : 0.010;
      const std::string name = "point_" + std::to_string(f) + "_" + std::to_string(a);
      const bool conv = !(f == 4 && a == 1);
      table["points"].push_back({{"problem.time.final", f},
                                 {"problem.point_constraints[1].amplitude", amp},
                                 {"converged", conv},
                                 {"result", "elsewhere/points/" + name}});
      const double e = 1e3 * amp * (0.01 + 0.002 * (f - 2.5) * (f - 2.5)) + (f == 3 ? 1e-6 : 0);
      fs::create_directories(d / "points" / name);
      std::ofstream(d / "points" / name / "speech_metrics.json")
          << json{{"energy",
                   {{"per_cycle_J", e},
                    {"per_second_W", f * e},
                    {"with_floor", {{"per_cycle_J", e + 0.2 / f}, {"per_second_W", f * e + 0.2}}}}}}
                 .dump();
    }
  std::ofstream(d / "table.json") << table.dump();
}

}  // namespace

TEST(RateMap, MinimaPerAmplitudeAndLargestAmplitudeWithinTheBudget) {
  dynopt::testing::TempDir box("rate_map");
  makeSweep(box.path);
  const auto m = dynopt::speech::writeRateMap(box.path, 0.25);
  // E(f, 5 mm) = 0.0725, 0.0525, 0.0525(+1e-6), 0.1125 J; E(f, 10 mm) = 0.145, 0.105, ... J
  ASSERT_EQ(m["minimum_per_amplitude"].size(), 2u);
  EXPECT_EQ(m["minimum_per_amplitude"][0]["frequency_hz"], 2.0);
  EXPECT_NEAR(m["minimum_per_amplitude"][0]["energy_per_cycle_J"].get<double>(), 0.0525, 1e-12);
  EXPECT_EQ(m["minimum_per_amplitude"][1]["frequency_hz"], 2.0);
  // with the floor (0.2 W / f per cycle) the minimum moves up in f: 5 mm: 0.2725, 0.1525,
  // 0.1192, 0.1625 -> 3 Hz
  EXPECT_EQ(m["minimum_per_amplitude_with_floor"][0]["frequency_hz"], 3.0);
  // power f E: 5 mm 0.0725, 0.105, 0.1575, 0.45 W; 10 mm 0.145, 0.21, 0.315, (unconverged)
  const auto& w = m["largest_amplitude_within_budget"];
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0]["largest_amplitude_m"], 0.010);
  EXPECT_EQ(w[1]["largest_amplitude_m"], 0.010);
  EXPECT_EQ(w[2]["largest_amplitude_m"], 0.005);
  EXPECT_TRUE(w[3]["largest_amplitude_m"].is_null());  // 0.45 W > budget; 10 mm unconverged
  EXPECT_NEAR(w[2]["power_W"].get<double>(), 3 * (0.0525 + 1e-6), 1e-12);
  const auto& wf = m["largest_amplitude_within_budget_with_floor"];
  EXPECT_TRUE(wf[0]["largest_amplitude_m"].is_null());  // 1 Hz: 0.2725 W (5 mm) > 0.25 W
  const auto m3 = dynopt::speech::computeRateMap(box.path, 0.3);  // 5 mm fits, 10 mm: 0.345 W
  EXPECT_EQ(m3["largest_amplitude_within_budget_with_floor"][0]["largest_amplitude_m"], 0.005);
  EXPECT_TRUE(m["energy_per_cycle_J"][1][3].is_null());
  // files
  EXPECT_TRUE(fs::exists(box.path / "rate_map.json"));
  const std::string svg = dynopt::testing::slurp(box.path / "energy_map.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("A (mm)"), std::string::npos);
  EXPECT_NE(svg.find("f (Hz)"), std::string::npos);
  EXPECT_NE(svg.find(">no result<"), std::string::npos);
  EXPECT_NE(svg.find("largest A with power &lt;= 0.25 W (net)"), std::string::npos);
}

TEST(RateMap, RefusesFoldersThatAreNotAnFTimesASweep) {
  dynopt::testing::TempDir box("rate_map_bad");
  EXPECT_THROW(dynopt::speech::computeRateMap(box.path, 1.0), dynopt::InputError);
  makeSweep(box.path);
  EXPECT_THROW(dynopt::speech::computeRateMap(box.path, 0.0), dynopt::InputError);
  json t = json::parse(dynopt::testing::slurp(box.path / "table.json"));
  t["axes"][1]["key"] = "transcription.intervals";
  std::ofstream(box.path / "table.json") << t.dump();
  try {
    dynopt::speech::computeRateMap(box.path, 1.0);
    FAIL() << "accepted an axis that is neither f nor A";
  } catch (const dynopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("transcription.intervals"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(box.path / "rate_map.json"));
}
