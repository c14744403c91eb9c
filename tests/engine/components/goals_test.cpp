// The registered costs and constraints (engine/components/goals.hpp) on the double integrator:
// known answers of each cost, normalisations, periodic maps, endpoint values, bounds on plant
// outputs, point constraints with collocation and multiple shooting, and their errors located
// at their key.
#include "engine/components/goals.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "engine/core/names.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/collocation.hpp"
#include "tests/support/integrators.hpp"
#include "tests/support/point_checks.hpp"
#include "tests/support/task_fixture.hpp"

using namespace dynopt;
using dynopt::testing::TaskFixture;

namespace {

const std::string& kDi = dynopt::testing::doubleIntegratorHs();

class GoalsTest : public TaskFixture {
 protected:
  /// The build error / the solution of the double integrator with these overrides.
  std::string err(const std::vector<std::string>& sets) { return buildError(kDi, sets); }
  Solution solved(const std::vector<std::string>& sets) { return solve(kDi, sets); }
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

TEST_F(GoalsTest, ControlEffortKnownAnswer) {
  const Solution s = solve(kDi);
  EXPECT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  ASSERT_EQ(s.cost_terms.size(), 1u);
  EXPECT_EQ(s.cost_terms[0].first, "control_effort");
}

TEST_F(GoalsTest, IntegralOfSquareMatchesControlEffort) {
  const Solution s = solve(kDi, {"problem.costs=[{type: integral_of_square, variables: [u]}]"});
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
}

TEST_F(GoalsTest, NormalisationByDurationAndDisplacement) {
  // T = 2 s, distance 1 m: J = 12 / T^3 = 1.5; by duration 0.75
  Solution s = solve(kDi, {"problem.time.final=2.0", "problem.costs[0].normalise=duration"});
  EXPECT_NEAR(s.objective, 0.75, 1e-7);
  // distance 2 m in 1 s: J = 12 * 4 = 48; by displacement x(tf) - x(0) = 2 -> 24
  s = solve(kDi, {"problem.final.x=2.0", "problem.costs[0].normalise=displacement",
                  "problem.costs[0].displacement.state=x"});
  EXPECT_NEAR(s.objective, 24.0, 1e-6);
  EXPECT_NE(buildError(kDi, {"problem.costs[0].normalise=displacement"})
                .find("problem.costs[0].displacement.state: required when normalise is "
                      "'displacement'"),
            std::string::npos);
}

TEST_F(GoalsTest, PeriodicMapWithSignAndOffset) {
  // x(tf) = x(0) + 1 and v(tf) = -v(0) = 0 replace the final bounds: same answer J* = 12
  const Solution s =
      solve(kDi, {"problem.final={}",
                  "problem.endpoint_constraints=[{type: periodic, map: [{from: x, to: x, offset: "
                  "1}, {from: v, to: v, sign: -1}]}]"});
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  const auto& tr = s.trajectory;
  EXPECT_NEAR(tr.states(tr.size() - 1, 0), 1.0, 1e-8);
}

TEST_F(GoalsTest, EndpointValueConstraintAndCost) {
  Solution s = solve(kDi, {"problem.final={v: 0.0}",
                           "problem.endpoint_constraints=[{type: endpoint_value, variable: x, "
                           "lower: 1.0, upper: 1.0}]"});
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  // the final position as a cost (weight 1) next to the effort: min int u^2 + 10 x(1)... with
  // x(1) free and v(1) = 0: x moves backwards; just check the term is reported and consistent
  s = solve(kDi,
            {"problem.final={v: 0.0}",
             "problem.costs[1]={type: endpoint_value, variable: x, weight: -1.0, name: reach}"});
  ASSERT_EQ(s.cost_terms.size(), 2u);
  EXPECT_EQ(s.cost_terms[1].first, "reach");
  EXPECT_NEAR(s.cost_terms[1].second, -s.trajectory.states(s.trajectory.size() - 1, 0), 1e-10);
  // min int u^2 - x(1): x(1) = 1/12 maximises -(12 x^2) + x, J = -1/48
  EXPECT_NEAR(s.objective, -1.0 / 48.0, 1e-8);
}

TEST_F(GoalsTest, AverageRateKnownAnswers) {
  // rest to rest over a distance D in time T costs 12 D^2 / T^3 (x'' = u, min int u^2)
  const std::string rate = "problem.endpoint_constraints=[{type: average_rate, variable: x, ";
  // fixed T = 2 s and a mean rate of 0.5 m/s: D = 1 m, J = 1.5
  Solution s = solve(kDi, {"problem.final={v: 0.0}", "problem.time.final=2.0",
                           rate + "lower: 0.5, upper: 0.5}]"});
  EXPECT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.objective, 1.5, 1e-7);
  EXPECT_NEAR(s.trajectory.states(s.trajectory.size() - 1, 0), 1.0, 1e-8);
  // free T in [1, 4] s at 0.5 m/s: J = 12 (T/2)^2 / T^3 = 3 / T, least at T = 4 s (D = 2 m)
  s = solve(kDi, {"problem.final={v: 0.0}", "problem.time.final=[1.0, 4.0]",
                  rate + "lower: 0.5, upper: 0.5}]"});
  EXPECT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.objective, 0.75, 1e-6);
  EXPECT_NEAR(s.trajectory.time.back(), 4.0, 1e-6);
  EXPECT_NEAR(s.trajectory.states(s.trajectory.size() - 1, 0), 2.0, 1e-6);
  // an inequality: T = 2 s, min 1.5 D^2 - 9 D wants D = 3 m (1.5 m/s); rate <= 1 m/s stops it
  // at D = 2 m, J = 6 - 18 = -12; the lower bound 0.25 m/s is inactive
  s = solve(kDi, {"problem.final={v: 0.0}", "problem.time.final=2.0",
                  rate + "lower: 0.25, upper: 1.0, name: speed}]",
                  "problem.costs[1]={type: endpoint_value, variable: x, weight: -9.0}"});
  EXPECT_TRUE(s.converged) << s.status;
  EXPECT_NEAR(s.objective, -12.0, 1e-6);
  EXPECT_NEAR(s.trajectory.states(s.trajectory.size() - 1, 0), 2.0, 1e-6);
  // errors at their key
  EXPECT_NE(err({"problem.endpoint_constraints=[{type: average_rate, variable: u, upper: 1.0}]"})
                .find("problem.endpoint_constraints[0].variable: 'u' is not a state"),
            std::string::npos);
  EXPECT_NE(err({rate + "lower: 2.0, upper: 1.0}]"}).find("problem.endpoint_constraints[0]"),
            std::string::npos);
  EXPECT_NE(err({rate + "}]"}).find("give a finite lower and/or upper bound"), std::string::npos);
  // 'value' is the equality in one key (a sweep axis sets it); not with lower/upper
  const Solution v = solve(kDi, {"problem.final={v: 0.0}", "problem.time.final=2.0",
                                 rate + "value: 0.5}]"});
  EXPECT_NEAR(v.objective, 1.5, 1e-7);
  EXPECT_NE(err({rate + "value: 0.5, lower: 0.1}]"})
                .find("problem.endpoint_constraints[0].value: give either value or lower/upper"),
            std::string::npos);
}

TEST_F(GoalsTest, PathBoundOnAPlantOutput) {
  // Bryson-Denham-like bound on kinetic energy v^2/2 <= 0.5 (|v| <= 1) while moving 1 m in 1 s:
  // feasible only with v = 1 throughout the interior, so the bound must bind.
  const Solution free = solve(kDi);
  const Solution s = solve(kDi, {"problem.path_constraints=[{type: bounds, variable: "
                                 "kinetic_energy, upper: 0.6}]"});
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.objective, free.objective + 1.0);
  for (int i = 0; i < s.trajectory.size(); i += 2)  // mesh points (HS interleaves midpoints)
    EXPECT_LE(0.5 * std::pow(s.trajectory.states(i, 1), 2), 0.6 + 1e-8);
}

TEST_F(GoalsTest, PlantOutputCostIntegratesPower) {
  // int u v dt = [v^2/2] from 0 to 1 = 0 for rest-to-rest at any feasible point (up to the
  // quadrature error, which the optimiser may exploit a little)
  const Solution s = solve(kDi, {"problem.costs[1]={type: plant_output, output: power, weight: "
                                 "1.0}",
                                 "transcription.intervals=40"});
  ASSERT_EQ(s.cost_terms.size(), 2u);
  EXPECT_EQ(s.cost_terms[1].first, "plant_output");
  EXPECT_NEAR(s.cost_terms[1].second, 0.0, 1e-5);
  EXPECT_NEAR(s.objective, 12.0, 1e-5);
  // an output's value at t0 or tf is an endpoint_value (kinetic energy at rest: 0); the retired
  // `at` of plant_output says so at its key
  const Solution e = solve(kDi, {"problem.costs[1]={type: endpoint_value, variable: "
                                 "kinetic_energy, at: final}"});
  EXPECT_NEAR(e.cost_terms[1].second, 0.0, 1e-12);
  EXPECT_NE(buildError(kDi, {"problem.costs[1]={type: plant_output, output: kinetic_energy, "
                             "at: final}"})
                .find("problem.costs[1].at: 'at' is no longer a key here: plant_output is the "
                      "integral of the output over the motion; for its value at t0 or tf use "
                      "{type: endpoint_value"),
            std::string::npos);
}

TEST(PointConstraintKnownAnswer, FormulaReducesToTheFreeOptimum) {
  EXPECT_NEAR(interiorPositionCost(0.5), 12.0, 1e-12);
}

TEST_F(GoalsTest, PointBoundsReadWriteAndSchema) {
  const LoadedTask t = task(kDi, {"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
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

TEST_F(GoalsTest, PointBoundsErrorsPointAtTheirKey) {
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: xx, at: 0.5, upper: 1}]"})
                .find("problem.point_constraints[0].variable: no state, control or output "
                      "matches 'xx' (did you mean 'x'?)"),
            std::string::npos);
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: powr, upper: 1}]"})
                .find("problem.point_constraints[0].variable: no state, control or output "
                      "matches 'powr' (did you mean 'power'?)"),
            std::string::npos);
  // the retired spelling `output: NAME` fails at its key and says how to write it now
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, output: power, upper: 1}]"})
                .find(":1:43: problem.point_constraints[0].output: 'output' is no longer a key "
                      "here: name the plant output with 'variable'"),
            std::string::npos)
      << err({"problem.point_constraints=[{type: bounds, output: power, upper: 1}]"});
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, upper: 1}]"})
                .find("problem.point_constraints[0].variable: missing required key 'variable'"),
            std::string::npos)
      << err({"problem.point_constraints=[{type: bounds, upper: 1}]"});
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: x, at: 1.5, upper: 1}]"})
                .find("problem.point_constraints[0].at"),
            std::string::npos);
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: x, lower: 2, upper: 1}]"})
                .find("lower exceeds upper"),
            std::string::npos);
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: x}]"})
                .find("give a finite lower and/or upper bound"),
            std::string::npos);
  // not on the collocation grid (10 Hermite-Simpson intervals: grid step 0.05; 0.53 is off it)
  EXPECT_NE(err({"problem.point_constraints=[{type: bounds, variable: x, at: 0.53, upper: 1}]"})
                .find("is not on the collocation grid"),
            std::string::npos)
      << err({"problem.point_constraints=[{type: bounds, variable: x, at: 0.53, upper: 1}]"});
  EXPECT_NE(err({"problem.point_constraints=[{type: boundz, variable: x}]"})
                .find("did you mean 'bounds'?"),
            std::string::npos);
}

TEST_F(GoalsTest, PointBoundsCollocationKnownAnswer) {
  const double c = 0.7;
  for (const char* tr : {"hermite_simpson", "trapezoidal"}) {
    const Solution s = solved({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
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
  const Solution s = solved({"problem.point_constraints=[{type: bounds, variable: kinetic_energy, "
                            "at: 0.5, upper: 0.5}]"});
  ASSERT_TRUE(s.converged);
  EXPECT_GT(s.objective, 12.0 + 1.0);
  double v_half = NAN;
  for (int i = 0; i < s.trajectory.size(); ++i)
    if (std::abs(s.trajectory.time[i] - 0.5) < 1e-12) v_half = s.trajectory.states(i, 1);
  EXPECT_NEAR(v_half, 1.0, 1e-7);
}

TEST_F(GoalsTest, PointConstraintsAreDescribed) {
  Study s(task(kDi, {"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, lower: 0.6, "
                "name: mid}]"}),
          reg, [](const std::string&) {});
  ASSERT_EQ(s.problem().point_constraints.size(), 1u);
  EXPECT_EQ(s.problem().point_constraints[0].tau, 0.5);
  EXPECT_NE(s.describe().find("point constraints (1):\n  mid: 1 row(s) at tau = 0.5"),
            std::string::npos)
      << s.describe();
}

TEST_F(GoalsTest, PointBoundsWithMultipleShooting) {
  const double c = 0.7;
  const Solution s = solved({"problem.point_constraints=[{type: bounds, variable: x, at: 0.5, "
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

// ---- symmetric periodic maps over states and controls ---------------------------------------

namespace {

/// Integrators a_r, a_l and c: states x/a_r v/a_r x/a_l v/a_l x/c v/c (0..5), controls u/a_r
/// u/a_l u/c (0..2).
PlantPtr sidedIntegrators() { return known::makeIntegrators({"a_r", "a_l", "c"}); }

EndpointConstraint periodic(const Plant& plant, const PeriodicConfig& c) {
  GoalContext ctx;
  ctx.plant = &plant;
  return buildPeriodic(c, ctx);
}

/// The message of the InputError buildPeriodic throws ("" when none).
std::string periodicError(const Plant& plant, const PeriodicConfig& c) {
  try {
    periodic(plant, c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

PeriodicConfig halfCycleMap() {
  PeriodicConfig c;
  c.states = {"?/c"};  // a glob: x/c, v/c periodic
  c.map = {{"*_r", "*_l", 1.0, 0.0}, {"*_l", "*_r", 1.0, 0.0}, {"u/c", "u/c", -1.0, 0.5}};
  return c;
}

}  // namespace

TEST(PeriodicMap, PairsRightAndLeftStatesAndControls) {
  const auto plant = sidedIntegrators();
  const auto el = plant->endpointLayout();
  const EndpointConstraint ec = periodic(*plant, halfCycleMap());
  // 2 identity rows, 3 + 3 sided rows (x, v, u of each side), 1 control row
  ASSERT_EQ(ec.fn->numOutputs(), 9);
  EXPECT_EQ(ec.lower, std::vector<double>(9, 0.0));
  EXPECT_EQ(ec.upper, std::vector<double>(9, 0.0));
  // values: r = y_to(tf) - sign y_from(t0) - offset at a random endpoint vector
  const auto w = dynopt::testing::randomPoint(el.size(), -2.0, 2.0, 5);
  std::vector<double> r(9);
  ec.fn->eval(nullptr, w.data(), r.data());
  const auto X0 = [&](int s) { return w[el.x0(s)]; };
  const auto XF = [&](int s) { return w[el.xf(s)]; };
  const auto U0 = [&](int j) { return w[el.u0(j)]; };
  const auto UF = [&](int j) { return w[el.uf(j)]; };
  const std::vector<double> want = {
      XF(4) - X0(4), XF(5) - X0(5),                 // x/c, v/c
      XF(2) - X0(0), XF(3) - X0(1), UF(1) - U0(0),  // *_r -> *_l: x, v, then u
      XF(0) - X0(2), XF(1) - X0(3), UF(0) - U0(1),  // *_l -> *_r
      UF(2) + U0(2) - 0.5};                         // u/c(tf) = -u/c(t0) + 0.5
  ASSERT_EQ(r.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(r[i], want[i], 1e-14) << "row " << i;
  dynopt::testing::expectDerivativesOk(*ec.fn, w);
}

TEST(PeriodicMap, FiniteDifferencesOfTheAssembledNlp) {
  // the map in a transcribed problem: the collocation NLP's Jacobian (endpoint rows that couple
  // the first and last states and control slots) against central differences, at a random point
  const auto plant = sidedIntegrators();
  for (const auto scheme : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson}) {
    ProblemBuilder b(plant);
    b.setTime({0.0, {0.5, 2.0}, 1.0});
    b.addEndpointConstraint(periodic(*plant, halfCycleMap()));
    const auto pl = plant->pointLayout();
    b.addCost({"effort", 1.0, CostKind::Integral,
               makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.u(1), 1.0, 0.0}}, 2.0, 0.0,
                            "u^2")});
    const Problem p = b.build();
    CollocationOptions o;
    o.scheme = scheme;
    o.intervals = 6;
    DirectCollocation dc(p, o);
    auto& nlp = dc.nlp();
    const auto z = dynopt::testing::randomPoint(nlp.numVariables(), -0.5, 0.5, 3);
    const auto r = checkNlp(nlp, z);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << ", missing " << r.missing;
  }
}

TEST(PeriodicMap, SymmetricHalfCycleKnownAnswer) {
  // a_r moves 0 -> ... and a_l 1 -> ... in 1 s with the half-cycle map x_l(tf) = x_r(0),
  // x_r(tf) = x_l(0), same for v and u: the optimum is the mirror pair x_l = 1 - x_r with
  // x_r = 3t^2 - 2t^3 (v(0) = -v(1) forces v(0) = 0 at the optimum), J* = 12 + 12
  const auto plant = known::makeIntegrators({"a_r", "a_l"});
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x/a_r", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x/a_l", {1.0, 1.0}, BoundsPart::Initial);
  PeriodicConfig c;
  c.map = {{"*_r", "*_l", 1.0, 0.0}, {"*_l", "*_r", 1.0, 0.0}};
  b.addEndpointConstraint(periodic(*plant, c));
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.u(1), 1.0, 0.0}}, 2.0, 0.0,
                          "u^2")});
  const Problem p = b.build();
  CollocationOptions o;
  o.scheme = CollocationScheme::HermiteSimpson;
  o.intervals = 10;
  DirectCollocation dc(p, o);
  IpoptOptions io;
  io.tolerance = 1e-10;
  io.bound_relax_factor = 0.0;
  io.progress = false;
  const NlpResult res = IpoptSolver(io).solve(dc.nlp());
  ASSERT_TRUE(res.converged()) << res.ipopt_message;
  EXPECT_NEAR(res.objective, 24.0, 1e-6);
  const Trajectory t = dc.unpack(res.z.data());
  const int n = t.size() - 1;
  // states x/a_r 0, v/a_r 1, x/a_l 2, v/a_l 3; controls u/a_r 0, u/a_l 1
  EXPECT_NEAR(t.states(n, 2), t.states(0, 0), 1e-9);
  EXPECT_NEAR(t.states(n, 0), t.states(0, 2), 1e-9);
  EXPECT_NEAR(t.states(n, 3), t.states(0, 1), 1e-9);
  EXPECT_NEAR(t.controls(n, 1), t.controls(0, 0), 1e-9);
  EXPECT_NEAR(t.controls(n, 0), t.controls(0, 1), 1e-9);
  EXPECT_NEAR(t.controls(0, 0), 6.0, 1e-6);  // u_r = 6 - 12 t
  EXPECT_NEAR(t.controls(n, 1), 6.0, 1e-6);
}

TEST(PeriodicMap, BadMapsAreErrors) {
  const auto plant = sidedIntegrators();
  const auto err = [&](PeriodicConfig c) { return periodicError(*plant, c); };
  PeriodicConfig c;
  // unknown names, with the closest match
  c.map = {{"x/a_r", "x/a_ll", 1.0, 0.0}};
  EXPECT_NE(err(c).find("map[0].to: no state or control 'x/a_ll' (did you mean 'x/a_l'?)"),
            std::string::npos)
      << err(c);
  c.map = {{"*_q", "*_l", 1.0, 0.0}};
  EXPECT_NE(err(c).find("map[0].from: no state or control matches '*_q'"), std::string::npos);
  c.map = {};
  c.controls = {"u/d"};
  EXPECT_NE(err(c).find("controls[0]: no control matches 'u/d'"), std::string::npos) << err(c);
  // a state mapped twice, at tf (identity and a map row) and at t0 (two rows from one state)
  c.controls = {};
  c.states = {"x/*"};
  c.map = {{"v/a_r", "x/a_l", 1.0, 0.0}};
  EXPECT_NE(err(c).find("map[0]: 'x/a_l' is mapped twice at the final time (first by states[0])"),
            std::string::npos)
      << err(c);
  c.states = {};
  c.map = {{"x/a_r", "x/a_l", 1.0, 0.0}, {"x/a_r", "x/c", 1.0, 0.0}};
  EXPECT_NE(err(c).find("map[1]: 'x/a_r' is mapped twice at the initial time (first by map[0])"),
            std::string::npos)
      << err(c);
  // a state onto a control, and a pattern whose partner is missing
  c.map = {{"x/*", "u/*", 1.0, 0.0}};
  EXPECT_NE(err(c).find("map[0].to: 'x/a_r' is a state but 'u/a_r' is a control"),
            std::string::npos)
      << err(c);
  c.map = {{"x/a_*", "x/*", 1.0, 0.0}};  // 'x/*' matches x/a_r with '*' = 'a_r': no x/a_a_r
  EXPECT_NE(err(c).find("map[0].to: 'x/a_r' has no partner: nothing matching 'x/a_*' has '*' = "
                        "'a_r'"),
            std::string::npos)
      << err(c);
}

TEST_F(GoalsTest, PeriodicMapPatternsAreCheckedAtTheirKey) {
  EXPECT_NE(err({"problem.endpoint_constraints=[{type: periodic, map: [{from: 'x*', to: v}]}]"})
                .find("problem.endpoint_constraints[0].map[0].to: 'from' and 'to' must both hold "
                      "one '*' or both be names"),
            std::string::npos);
  EXPECT_NE(err({"problem.endpoint_constraints=[{type: periodic, map: [{from: '?', to: v}]}]"})
                .find("map[0].from: '?': give a name or a pattern with one '*'"),
            std::string::npos);
  EXPECT_NE(err({"problem.endpoint_constraints=[{type: periodic, map: [{from: '**', to: "
                 "'*'}]}]"})
                .find("map[0].from: '**': give a name or a pattern with one '*'"),
            std::string::npos);
  // controls map like states: u(tf) = -u(t0) is satisfied by the rest-to-rest optimum
  const Solution s = solved({"problem.endpoint_constraints=[{type: periodic, map: [{from: u, "
                             "to: u, sign: -1}]}]"});
  ASSERT_TRUE(s.converged);
  EXPECT_NEAR(s.objective, 12.0, 1e-7);
  const auto& t = s.trajectory;
  EXPECT_NEAR(t.controls(t.size() - 1, 0), -t.controls(0, 0), 1e-8);
}

TEST(AverageRate, RowsAndDerivativesOnTheEndpointLayout) {
  // the rows x_f - x_0 - r (t_f - t_0) at a random endpoint input; linear, so FD-exact
  const PlantPtr plant = known::makeIntegrators({"a"});
  GoalContext ctx;
  ctx.plant = plant.get();
  AverageRateConfig c;
  c.variable = "x/a";
  c.lower = 0.5;
  c.upper = 2.0;
  const EndpointConstraint ec = buildAverageRate(c, ctx);
  const auto el = plant->endpointLayout();
  ASSERT_EQ(ec.fn->numOutputs(), 2);
  const std::vector<double> e = dynopt::testing::randomPoint(el.size(), -1.0, 2.0, 7);
  std::vector<double> y(2);
  ec.fn->eval(nullptr, e.data(), y.data());
  const int x = indexOf(plant->stateNames(), "x/a");
  const double d = e[el.xf(x)] - e[el.x0(x)], T = e[el.tf()] - e[el.t0()];
  EXPECT_NEAR(y[0], d - 0.5 * T, 1e-14);
  EXPECT_NEAR(y[1], d - 2.0 * T, 1e-14);
  EXPECT_EQ(ec.lower, (std::vector<double>{0.0, -kInf}));
  EXPECT_EQ(ec.upper, (std::vector<double>{kInf, 0.0}));
  dynopt::testing::expectDerivativesOk(*ec.fn, e);
  c.upper = 0.5;  // an equality: one row
  EXPECT_EQ(buildAverageRate(c, ctx).fn->numOutputs(), 1);
}
