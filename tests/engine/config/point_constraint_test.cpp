// problem.point_constraints: reading, errors at their key, and known answers with collocation and
// multiple shooting (the double integrator with an interior position constraint).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/components/goals.hpp"
#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "engine/study/study.hpp"
#include "tasks/examples/register_examples.hpp"

using namespace dynopt;

namespace {

class PointConstraintTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  LoadedTask task(const std::vector<std::string>& sets) {
    ConfigNode root = parseYaml(kDi, "t.yaml");
    for (size_t i = 0; i < sets.size(); ++i) applyOverride(root, sets[i], static_cast<int>(i) + 1);
    return readTask(root, reg, "t.yaml");
  }
  std::string error(const std::vector<std::string>& sets) {
    try {
      Study s(task(sets), reg, [](const std::string&) {});
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("WRONG EXCEPTION: ") + e.what();
    }
    return "";
  }
  Solution solve(const std::vector<std::string>& sets) {
    Study s(task(sets), reg, [](const std::string&) {});
    return s.solve();
  }
  RegistrySet reg;
  static constexpr const char* kDi = R"(name: di
plant: { type: double_integrator }
problem:
  time: { initial: 0.0, final: 1.0 }
  initial: { x: 0.0, v: 0.0 }
  final: { x: 1.0, v: 0.0 }
  costs:
    - { type: control_effort, weight: 1.0 }
transcription: { type: hermite_simpson, intervals: 10 }
solver: { type: ipopt, tolerance: 1.0e-10, progress: false, bound_relax_factor: 0 }
)";
};

/// min int_0^1 u^2 dt, x'' = u, rest to rest from 0 to 1 with x(1/2) = c. The costate of v is
/// continuous, so u is continuous and piecewise linear with a slope jump at t = 1/2:
/// u = a0 + a1 t on [0, 1/2], u = u_h + b1 s (s = t - 1/2) after it.
double interiorPositionCost(double c) {
  // unknowns a0, a1, b1: x(1/2) = c, v(1) = 0, x(1) = 1
  Eigen::Matrix3d A;
  Eigen::Vector3d b(c, 0.0, 1.0);
  // x_h = a0/8 + a1/48, v_h = a0/2 + a1/8, u_h = a0 + a1/2
  A << 1.0 / 8, 1.0 / 48, 0.0,                                        // x_h
      1.0 / 2 + 1.0 / 2, 1.0 / 8 + 1.0 / 4, 1.0 / 8,                  // v_h + u_h/2 + b1/8
      1.0 / 8 + 1.0 / 4 + 1.0 / 8, 1.0 / 48 + 1.0 / 16 + 1.0 / 16, 1.0 / 48;  // x(1)
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const double a0 = s[0], a1 = s[1], b1 = s[2], uh = a0 + a1 / 2, h = 0.5;
  const double j1 = a0 * a0 * h + a0 * a1 * h * h + a1 * a1 * h * h * h / 3;
  const double j2 = uh * uh * h + uh * b1 * h * h + b1 * b1 * h * h * h / 3;
  return j1 + j2;
}

}  // namespace

TEST(PointConstraintKnownAnswer, FormulaReducesToTheFreeOptimum) {
  EXPECT_NEAR(interiorPositionCost(0.5), 12.0, 1e-12);
}

TEST_F(PointConstraintTest, ReadWriteAndSchema) {
  const LoadedTask t = task({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
                             "lower: 0.7, upper: 0.7}]"});
  ASSERT_EQ(t.config.problem.point_constraints.size(), 1u);
  const auto& c = t.config.problem.point_constraints[0].as<PointBoundsConfig>();
  EXPECT_EQ(c.variable, "x");
  EXPECT_EQ(c.at, 0.5);
  EXPECT_NE(resolvedYaml(t.config).find("point_constraints"), std::string::npos);
  // the resolved YAML reads back to the same config
  const LoadedTask again = readTask(parseYaml(resolvedYaml(t.config), "r.yaml"), reg, "r.yaml");
  EXPECT_EQ(again.config, t.config);
  bool listed = false;
  for (const auto* r : reg.all()) listed = listed || r->kind() == "point_constraint";
  EXPECT_TRUE(listed);
}

TEST_F(PointConstraintTest, ErrorsPointAtTheirKey) {
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: xx, at: 0.5, upper: 1}]"})
                .find("problem.point_constraints[0].variable: no state, control or output "
                      "matches 'xx' (did you mean 'x'?)"),
            std::string::npos);
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: powr, upper: 1}]"})
                .find("problem.point_constraints[0].variable: no state, control or output "
                      "matches 'powr' (did you mean 'power'?)"),
            std::string::npos);
  // the retired spelling `output: NAME` fails at its key and says how to write it now
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, output: power, upper: 1}]"})
                .find(":1:43: problem.point_constraints[0].output: 'output' is no longer a key "
                      "here: name the plant output with 'variable'"),
            std::string::npos)
      << error({"problem.point_constraints=[{type: bounds, output: power, upper: 1}]"});
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, upper: 1}]"})
                .find("problem.point_constraints[0].variable: missing required key 'variable'"),
            std::string::npos)
      << error({"problem.point_constraints=[{type: bounds, upper: 1}]"});
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: x, at: 1.5, upper: 1}]"})
                .find("problem.point_constraints[0].at"),
            std::string::npos);
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: x, lower: 2, upper: 1}]"})
                .find("lower exceeds upper"),
            std::string::npos);
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: x}]"})
                .find("give a finite lower and/or upper bound"),
            std::string::npos);
  // not on the collocation grid (10 Hermite-Simpson intervals: grid step 0.05, 0.53 is no grid point)
  EXPECT_NE(error({"problem.point_constraints=[{type: bounds, variable: x, at: 0.53, upper: 1}]"})
                .find("is not on the collocation grid"),
            std::string::npos)
      << error({"problem.point_constraints=[{type: bounds, variable: x, at: 0.53, upper: 1}]"});
  EXPECT_NE(error({"problem.point_constraints=[{type: boundz, variable: x}]"})
                .find("did you mean 'bounds'?"),
            std::string::npos);
}

TEST_F(PointConstraintTest, CollocationKnownAnswer) {
  const double c = 0.7;
  for (const char* tr : {"hermite_simpson", "trapezoidal"}) {
    const Solution s = solve({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
                              "lower: 0.7, upper: 0.7}]",
                              std::string("transcription.type=") + tr,
                              "transcription.intervals=40"});
    ASSERT_TRUE(s.converged) << tr << " " << s.status;
    // Hermite-Simpson is exact for the piecewise cubic optimum; trapezoidal to O(h^2)
    EXPECT_NEAR(s.objective, interiorPositionCost(c),
                std::string(tr) == "hermite_simpson" ? 1e-6 : 2e-2 * interiorPositionCost(c))
        << tr;
    const auto& t = s.trajectory;
    double x_half = NAN;
    for (int i = 0; i < t.size(); ++i)
      if (std::abs(t.time[i] - 0.5) < 1e-12) x_half = t.states(i, 0);
    EXPECT_NEAR(x_half, c, 1e-8) << tr;
  }
  // an inequality on a plant output: kinetic energy at mid-motion <= 0.5 (v <= 1, the free
  // optimum has v(1/2) = 1.5)
  const Solution s = solve({"problem.point_constraints=[{type: bounds, variable: kinetic_energy, "
                            "at: 0.5, upper: 0.5}]"});
  ASSERT_TRUE(s.converged);
  EXPECT_GT(s.objective, 12.0 + 1.0);
  double v_half = NAN;
  for (int i = 0; i < s.trajectory.size(); ++i)
    if (std::abs(s.trajectory.time[i] - 0.5) < 1e-12) v_half = s.trajectory.states(i, 1);
  EXPECT_NEAR(v_half, 1.0, 1e-7);
}

TEST_F(PointConstraintTest, DescribeListsThem) {
  Study s(task({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, lower: 0.6, "
                "name: mid}]"}),
          reg, [](const std::string&) {});
  ASSERT_EQ(s.problem().point_constraints.size(), 1u);
  EXPECT_EQ(s.problem().point_constraints[0].tau, 0.5);
  EXPECT_NE(s.describe().find("point constraints (1):\n  mid: 1 row(s) at tau = 0.5"),
            std::string::npos)
      << s.describe();
}

TEST_F(PointConstraintTest, MultipleShootingHonoursThem) {
  const double c = 0.7;
  const Solution s = solve({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
                            "lower: 0.7, upper: 0.7}]",
                            "transcription={type: multiple_shooting, intervals: 4, "
                            "control_nodes: 41}",
                            "solver.hessian=limited_memory", "solver.tolerance=1e-8"});
  ASSERT_TRUE(s.converged) << s.status;
  // piecewise-linear controls with a node at 1/2 represent the optimum exactly
  EXPECT_NEAR(s.objective, interiorPositionCost(c), 1e-5);
  double x_half = NAN;
  for (int i = 0; i < s.trajectory.size(); ++i)
    if (std::abs(s.trajectory.time[i] - 0.5) < 1e-12) x_half = s.trajectory.states(i, 0);
  EXPECT_NEAR(x_half, c, 1e-6);
}
