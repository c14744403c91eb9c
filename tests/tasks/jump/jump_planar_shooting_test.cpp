// The paper's method on the planar squat jump (configs/jump/squat_jump_planar_shooting.yaml:
// multiple shooting over 16 linear excitation nodes, CVODES with sensitivities), started from
// the collocation solution (squat_jump_planar.yaml's shipped guess, also the shooting task's
// guess), against that collocation solution run as a user runs it (a warm start from its
// shipped NLP point). The shooting's first iterate carries continuity defects of ~1.5e-2 (the
// collocation's trapezoidal states between the shooting nodes); within 8 iterations they must
// fall below 1e-3 while the jump height stays within the 2 % of the collocation's, and
// the shooting's own CVODES re-simulation must agree with it. Eight iterations, not a converged
// solve: later L-BFGS iterations leave this optimum (the task file gives the measurements).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/cli.hpp"
#include "tests/support/shipped_runs.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using dynopt::testing::slurp;

TEST(JumpPlanarShooting, StartedFromCollocationItStaysWithinTwoPercentAndCloses) {
  dynopt::testing::TempDir dir("jump_planar_shooting");
  const auto c = dynopt::testing::runShippedWarmStart(dir.path, "jump/squat_jump_planar.yaml");
  ASSERT_FALSE(c.is_null());
  EXPECT_TRUE(c["converged"].get<bool>());
  EXPECT_LE(c["iterations"].get<int>(), 3);
  const auto cm = nlohmann::json::parse(slurp(dir.path / "out" / "jump_metrics.json"));

  const fs::path task =
      fs::path(DYNOPT_SOURCE_DIR) / "configs" / "jump" / "squat_jump_planar_shooting.yaml";
  const auto r = dynopt::testing::runDynopt(
      dir.path, "run '" + task.string() + "' -o shoot --set solver.max_iterations=8 "
                "--set output.report=false --set solver.progress=false");
  // exit 3: the iteration limit (a result is written, not a converged one)
  ASSERT_EQ(r.code, 3) << r.err;
  const auto s = nlohmann::json::parse(slurp(dir.path / "shoot" / "summary.json"));
  const auto sm = nlohmann::json::parse(slurp(dir.path / "shoot" / "jump_metrics.json"));
  const double hc = cm["jump_height_m"].get<double>(), hs = sm["jump_height_m"].get<double>();
  const double viol = s["max_constraint_violation"].get<double>();
  const auto& rs = sm["resimulation"];
  std::printf("planar jump: collocation %.4f m; shooting after %d iterations (%.1f s) %.4f m "
              "(%+.2f %%), max violation %.2e\n",
              hc, s["iterations"].get<int>(), s["wall_seconds"].get<double>(), hs,
              100.0 * (hs - hc) / hc, viol);
  EXPECT_EQ(s["iterations"].get<int>(), 8);
  EXPECT_LT(viol, 1e-3);
  EXPECT_LE(std::abs(hs - hc), 0.02 * hc);
  ASSERT_TRUE(rs["completed"].get<bool>());
  EXPECT_LT(std::abs(rs["apex_difference_m"].get<double>()), 0.01);
}
