// The planar walk (configs/walk/walk_planar.yaml) from its shipped guess and NLP point (dynopt's
// own solution of the task with Ipopt's multipliers, made by the pipeline in the task file):
// the run is a warm start that converges within a few iterations, at a speed the optimiser
// chose, with the walk's post step writing its metrics. The test fails when the task, the model
// or the transcription changes so that the shipped point no longer matches the NLP or no longer
// solves it: then regenerate both with the pipeline in the task file.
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

TEST(WalkPlanarWarmStart, ShippedGuessConvergesToAWalkAtAChosenSpeed) {
  dynopt::testing::TempDir dir("walk_planar");
  const auto s = dynopt::testing::runShippedWarmStart(dir.path, "walk/walk_planar.yaml");
  ASSERT_FALSE(s.is_null());
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_LE(s["iterations"].get<int>(), 10);  // measured: 4
  // the regularisation terms (excitations, accelerations) stay small next to the objective
  // (issue 12: <= 5 %); the lumbar reserve is the planar model's trunk actuator, its effort a
  // cost of its own (reported, below 5 % as well)
  const auto& terms = s["cost_terms"];
  const double objective = s["objective"].get<double>();
  const double reg = terms["excitation_regularisation"].get<double>() +
                     terms["acceleration_regularisation"].get<double>();
  EXPECT_GT(terms["metabolic_energy_per_metre"].get<double>(), 0.9 * objective);
  EXPECT_LE(reg, 0.05 * objective) << terms.dump();
  EXPECT_LE(terms["lumbar_reserve"].get<double>(), 0.05 * objective) << terms.dump();
  const auto m = nlohmann::json::parse(slurp(dir.path / "out" / "walk_metrics.json"));
  const double speed = m["speed_m_per_min"].get<double>();
  const double stance = m["stance_fraction"].get<double>();
  std::printf("planar walk: %d iterations, %.1f s; speed %.1f m/min, stance %.1f %%, metabolic "
              "rate %.2f W/kg, cost of transport %.2f J/(kg m)\n",
              s["iterations"].get<int>(), s["wall_seconds"].get<double>(), speed, 100 * stance,
              m["metabolic_rate_W_per_kg"].get<double>(),
              m["cost_of_transport_J_per_kg_m"].get<double>());
  // a walk: each foot on the ground more than half the stride (double support), at a speed the
  // optimiser chose (not the 78 m/min of the first stage)
  EXPECT_GT(stance, 0.5);
  EXPECT_GT(std::abs(speed - 78.0), 1.0);
}
