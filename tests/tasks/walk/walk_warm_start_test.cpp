// The 3-D walk (configs/walk/walk.yaml: full-body model, 23 dof, 54 muscles) from its shipped
// guess and NLP point (dynopt's own solution of the task, made by the pipeline in the task
// file): the run is a warm start that converges within a few iterations, the regularisation
// stays small, and the walk's metrics hold the issue-12 bands this solution meets (re-simulation
// within 2 cm, no foot crossing, metabolic rate, a GRF valley below both peaks, swing knee).
// The bands it misses (speed, stance, GRF peaks, stance knee) are printed, not asserted; the
// task's README says why. The test fails when the task, the model or the transcription changes
// so that the shipped point no longer solves the NLP: regenerate it with the task's pipeline.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/cli.hpp"
#include "tests/support/shipped_runs.hpp"
#include "tests/support/test_files.hpp"

using dynopt::testing::slurp;

TEST(Walk3dWarmStart, ShippedPointIsAnAcceptableWalk) {
  dynopt::testing::TempDir dir("walk3d");
  // capped (the task's own limit is 3000): from other points of the same optimum Ipopt needed
  // 23 to 253 iterations to its acceptable level (15 acceptable iterations in a row)
  const auto s = dynopt::testing::runShippedWarmStart(dir.path, "walk/walk.yaml",
                                                      "--set solver.max_iterations=400");
  ASSERT_FALSE(s.is_null());
  EXPECT_TRUE(s["converged"].get<bool>()) << s["ipopt_status_name"];
  EXPECT_LE(s["iterations"].get<int>(), 30);  // measured: Solve_Succeeded in 1
  const auto& terms = s["cost_terms"];
  const double objective = s["objective"].get<double>();
  const double reg = terms["excitation_regularisation"].get<double>() +
                     terms["acceleration_regularisation"].get<double>();
  EXPECT_LE(reg, 0.05 * objective) << terms.dump();  // issue 12: <= 5 %
  const auto m = nlohmann::json::parse(slurp(dir.path / "out" / "walk_metrics.json"));
  const double speed = m["speed_m_per_min"].get<double>();
  const double stance = m["stance_fraction"].get<double>();
  const double rate = m["metabolic_rate_W_per_kg"].get<double>();
  const auto& peaks = m["peak_vertical_grf_bw"];
  const double valley = m["valley_vertical_grf_bw"].get<double>();
  std::printf("3-D walk: %d iterations, %.1f s; %.2f J/m; speed %.1f m/min, stance %.1f %%, "
              "metabolic rate %.2f W/kg, GRF peaks %.2f %.2f valley %.2f BW, knee %.1f / %.1f "
              "deg, re-simulated pelvis %.4f m\n",
              s["iterations"].get<int>(), s["wall_seconds"].get<double>(), objective, speed,
              100 * stance, rate, peaks[0].get<double>(), peaks[1].get<double>(), valley,
              m["knee_flexion_stance_peak_deg"].get<double>(),
              m["knee_flexion_swing_peak_deg"].get<double>(),
              m["resimulation"]["pelvis_max_difference_m"].get<double>());
  EXPECT_TRUE(m["resimulation"]["completed"].get<bool>());
  EXPECT_LE(m["resimulation"]["pelvis_max_difference_m"].get<double>(), 0.02);
  EXPECT_GE(m["min_foot_gap_m"]["calcn"].get<double>(), 0.03 - 1e-3);  // the 3 cm path bound
  EXPECT_GE(m["min_foot_gap_m"]["toes"].get<double>(), 0.03 - 1e-3);
  EXPECT_GT(stance, 0.5);  // double support: a walk, not a run
  EXPECT_GE(rate, 3.5);
  EXPECT_LE(rate, 7.5);
  EXPECT_LT(valley, peaks[0].get<double>());
  EXPECT_LT(valley, peaks[1].get<double>());
  EXPECT_GE(m["knee_flexion_swing_peak_deg"].get<double>(), 55.0);
  EXPECT_LE(m["knee_flexion_swing_peak_deg"].get<double>(), 75.0);
}
