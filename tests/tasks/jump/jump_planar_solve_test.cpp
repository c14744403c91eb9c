// The planar squat jump (configs/jump/squat_jump_planar.yaml) solved end to end by the
// command-line tool: the cold-start pipeline (forward-simulated push, then the solve from it
// without the shipped NLP point) converges, and the solution is dynamically consistent to the
// stated tolerance.
// (The 3-D jump is a benchmark: scripts/bench_jump.sh 3d.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/cli.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using dynopt::testing::runDynopt;
using dynopt::testing::slurp;

namespace {
const fs::path kJumpDir = fs::path(DYNOPT_SOURCE_DIR) / "configs" / "jump";
}

TEST(JumpPlanarSolve, ColdStartPipelineConvergesToAConsistentJump) {
  dynopt::testing::TempDir dir("jump_planar");
  const std::string task = "'" + (kJumpDir / "squat_jump_planar.yaml").string() + "'";
  // 1. the guess: the forward-simulated push (no optimisation)
  auto r = runDynopt(dir.path, "jump guess " + task + " --step 0.0025 -o guess.sto");
  ASSERT_EQ(r.code, 0) << r.err;
  // 2. the solve from it, without the shipped NLP point (a cold start)
  r = runDynopt(dir.path, "run " + task + " --set problem.guess.file=guess.sto -o out "
                          "--set 'problem.guess.nlp_point=\"\"' "
                          "--set output.report=false --set solver.progress=false");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(dir.path / "out" / "summary.json"));
  EXPECT_TRUE(s["converged"].get<bool>());
  const double apex = -s["cost_terms"]["apex_height"].get<double>();
  const double tf = s["final_time_s"].get<double>();
  std::printf("planar jump: %s, %d iterations, %.1f s (NLP evaluations %.1f s), tf %.3f s, "
              "apex %.4f m\n",
              s["status"].get<std::string>().c_str(), s["iterations"].get<int>(),
              s["wall_seconds"].get<double>(), s["time"]["nlp_evaluation_s"].get<double>(), tf,
              apex);
  // a push of a few tenths of a second that raises the COM (0.79 m in the squat) by more
  // than the forward-simulated guess does (apex 1.09 m) and ends before the time bound
  EXPECT_GT(apex, 1.15);
  EXPECT_LT(apex, 1.6);
  EXPECT_GT(tf, 0.15);
  EXPECT_LT(tf, 0.9);
  // 3. dynamic consistency: CVODES re-simulation of the solution's controls (jump_metrics.json
  // of the automatic post step) within the 1 cm (measured: 0.2 mm with the excitations
  // on 16 nodes and 200 intervals; 3.7 cm with excitations at every point of 100 intervals)
  const auto m = nlohmann::json::parse(slurp(dir.path / "out" / "jump_metrics.json"));
  const auto& rs = m["resimulation"];
  ASSERT_TRUE(rs["completed"].get<bool>());
  const double diff = rs["apex_difference_m"].get<double>();
  std::printf("jump height %.3f m, take-off %.2f m/s, peak vertical GRF %.0f N, fore-aft %.0f N, "
              "re-simulation apex difference %+.4f m\n",
              m["jump_height_m"].get<double>(), m["takeoff_velocity_m_s"].get<double>(),
              m["peak_vertical_grf_N"].get<double>(), m["peak_fore_aft_grf_N"].get<double>(),
              diff);
  EXPECT_LT(std::abs(diff), 0.01);
}
