// Mixed control layouts (collocation with `controls: nodes` and `mesh_controls`): some controls
// on the piecewise-linear nodes, the others on every collocation point. The layout's slots,
// names and weights; a control whose optimum is not linear keeps the mesh's answer while a
// linear one is exact on nodes; FD derivatives of the assembled NLP; the errors of bad
// `mesh_controls` at their key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/components/transcriptions.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/transcription/collocation.hpp"
#include "engine/transcription/control_layout.hpp"
#include "tests/support/integrators.hpp"
#include "tests/support/task_fixture.hpp"
#include "tests/support/tight_solve.hpp"

using namespace dynopt;

namespace {

/// Two rest-to-rest double integrators x: 0 -> 1 in 1 s, cost int u_a^2 + u_b^2: u_a is free
/// (optimum 6 - 12 t, linear), u_b is bounded to [-4, 5] so that its optimum saturates (not
/// linear: nodes cannot hold it).
Problem twoMovingIntegrators() {
  auto plant = known::makeIntegrators({"a", "b"});
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x/*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v/*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x/*", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v/*", {0.0, 0.0}, BoundsPart::Final);
  b.setBounds("u/a", {-50.0, 50.0});
  b.setBounds("u/b", {-4.0, 5.0});
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.u(1), 1.0, 0.0}}, 2.0, 0.0,
                          "u_a^2 + u_b^2")});
  return b.build();
}

CollocationOptions options(ControlMode mode, std::vector<std::string> mesh = {}) {
  CollocationOptions o;
  o.scheme = CollocationScheme::Trapezoidal;
  o.intervals = 40;
  o.controls = mode;
  o.control_nodes = 6;
  o.mesh_controls = std::move(mesh);
  return o;
}

using Solved = dynopt::testing::TightSolve;
Solved solve(DirectCollocation& t) { return dynopt::testing::solveTight(t); }

}  // namespace

TEST(MixedControls, LayoutSlotsNamesAndWeights) {
  const Problem p = twoMovingIntegrators();
  ControlLayout cl(p, 11, 5, {false, true});  // u/a on 5 nodes, u/b on 11 points
  EXPECT_TRUE(cl.mixed());
  EXPECT_EQ(cl.kind(0), ControlLayout::Kind::Nodes);
  EXPECT_EQ(cl.kind(1), ControlLayout::Kind::Points);
  EXPECT_EQ(cl.numSlots(0), 5);
  EXPECT_EQ(cl.numSlots(1), 11);
  EXPECT_EQ(cl.variable(2, 0).name, "u/a#node2");
  EXPECT_EQ(cl.variable(3, 1).name, "u/b@3");
  EXPECT_EQ(cl.variable(10, 1).bounds.upper, 5.0);
  EXPECT_EQ(cl.summary(), "controls 1 free x 5 nodes + 1 free x 11, 0 tied");
  int id = 0;
  auto next = [&](const VariableSpec&) { return id++; };
  for (int k = 0; k < 11; ++k) cl.addSlot(ControlLayout::Kind::Points, k, next);
  for (int k = 0; k < 5; ++k) cl.addSlot(ControlLayout::Kind::Nodes, k, next);
  EXPECT_EQ(id, 16);
  EXPECT_EQ(cl.var(0, 1), 0);   // the point slots came first
  EXPECT_EQ(cl.var(0, 0), 11);
  // u/a at tau 0.3: nodes 1 (0.25) and 2 (0.5), weights 0.8 and 0.2
  const ControlTerms ta = cl.terms(0, 0.3);
  ASSERT_EQ(ta.count, 2);
  EXPECT_EQ(ta.terms[0].var, 12);
  EXPECT_NEAR(ta.terms[0].weight, 0.8, 1e-15);
  EXPECT_EQ(ta.terms[1].var, 13);
  // u/b at the point tau 0.3: that point's slot alone
  const ControlTerms tb = cl.terms(1, 0.3);
  ASSERT_EQ(tb.count, 1);
  EXPECT_EQ(tb.terms[0].var, 3);
  // uniform layouts are not mixed and keep their one kind
  EXPECT_FALSE(ControlLayout(p, ControlLayout::Kind::Nodes, 5).mixed());
  EXPECT_EQ(ControlLayout(p, 11, 5, {true, true}).summary(), "controls 2 free x 11, 0 tied");
}

TEST(MixedControls, ATieBetweenAPointAndANodeControlIsAnError) {
  const Problem p = known::twoIntegrators(true, 1.0);  // u/b = u/a
  EXPECT_THROW(ControlLayout(p, 11, 5, {false, true}), InputError);
  EXPECT_NO_THROW(ControlLayout(p, 11, 5, {true, true}));
  TranscriptionContext ctx;
  ctx.problem = &p;
  ctx.path = "transcription";
  try {
    buildCollocation(options(ControlMode::Nodes, {"u/b"}), ctx);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("transcription.mesh_controls: 'u/b' is tied to 'u/a'"),
              std::string::npos)
        << e.what();
  }
}

TEST(MixedControls, NodesHoldTheLinearOptimumAndTheMeshTheSaturatedOne) {
  const Problem p = twoMovingIntegrators();
  DirectCollocation mesh(p, options(ControlMode::MeshPoints));
  DirectCollocation nodes(p, options(ControlMode::Nodes));
  DirectCollocation mixed(p, options(ControlMode::Nodes, {"u/b"}));
  EXPECT_EQ(mixed.nlp().numVariables(), 4 * 41 + 6 + 41);
  const Solved sm = solve(mesh), sn = solve(nodes), sx = solve(mixed);
  // the saturated u_b costs more on 6 nodes than on the mesh: the mixed layout keeps the mesh's
  const double Jb_gap = sn.r.objective - sm.r.objective;
  EXPECT_GT(Jb_gap, 1e-3 * sm.r.objective) << sn.r.objective << " vs " << sm.r.objective;
  EXPECT_NEAR(sx.r.objective, sm.r.objective, 0.1 * Jb_gap) << sx.r.objective;
  const Trajectory& t = sx.traj;
  double ub_max = -1e9;
  for (int i = 0; i < t.size(); ++i) ub_max = std::max(ub_max, t.controls(i, 1));
  EXPECT_NEAR(ub_max, 5.0, 1e-6);  // the bound is active on the mesh
  // u_a is the linear interpolant of its 6 nodes at every point: zero second differences
  // inside each node segment (nodes at i = 0, 8, 16, ..., 40)
  for (int i = 1; i < t.size() - 1; ++i) {
    if (i % 8 == 0) continue;
    const double d2 = t.controls(i - 1, 0) - 2 * t.controls(i, 0) + t.controls(i + 1, 0);
    EXPECT_NEAR(d2, 0.0, 1e-9) << "point " << i;
  }
  // and near the linear optimum 6 - 12 t (trapezoidal, 40 intervals)
  for (int i = 0; i < t.size(); ++i)
    EXPECT_NEAR(t.controls(i, 0), 6.0 - 12.0 * t.time[i], 0.05) << "point " << i;
}

TEST(MixedControls, AssembledNlpDerivativesMatchFiniteDifferences) {
  for (auto scheme : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson}) {
    CollocationOptions o = options(ControlMode::Nodes, {"u/b"});
    o.scheme = scheme;
    o.intervals = 8;
    o.interpolate_control_midpoints = true;  // on u_b's midpoints only
    DirectCollocation t(twoMovingIntegrators(), o);
    ASSERT_TRUE(t.nlp().hasHessian());
    const int n = t.nlp().numVariables(), m = t.nlp().numConstraints();
    std::vector<double> z(n), zl(n), zu(n), gl(m), gu(m);
    t.nlp().startPoint(z.data());
    t.nlp().bounds(zl.data(), zu.data(), gl.data(), gu.data());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-0.2, 0.2);
    for (int j = 0; j < n; ++j) z[j] = std::clamp(z[j] + U(rng), zl[j], zu[j]);
    const auto r = checkNlp(t.nlp(), z, 2.5e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << ", missing " << r.missing;
    EXPECT_GT(r.checked, 0);
    if (scheme == CollocationScheme::HermiteSimpson) {  // 8 midpoint rows, for u_b alone
      EXPECT_EQ(m, 4 * 2 * 8 + 8);
    }
  }
}

class MixedControlsConfig : public dynopt::testing::TaskFixture {};

TEST_F(MixedControlsConfig, BadMeshControlsAreNamedAtTheirKey) {
  const std::string& di = dynopt::testing::doubleIntegratorHs();
  const std::string e1 =
      buildError(di, {"transcription={type: trapezoidal, controls: nodes, mesh_controls: [w]}"});
  EXPECT_NE(e1.find("transcription.mesh_controls[0]: 'w' matches no control"), std::string::npos)
      << e1;
  EXPECT_NE(e1.find(":1:"), std::string::npos) << e1;  // at its line and column
  const std::string e2 = buildError(di, {"transcription={type: trapezoidal, mesh_controls: [u]}"});
  EXPECT_NE(e2.find("transcription.mesh_controls: is only used with controls: nodes"),
            std::string::npos)
      << e2;
  // a good one solves: the double integrator's one control on the mesh again
  const auto s = solve(di, {"transcription={type: trapezoidal, intervals: 20, controls: nodes, "
                            "control_nodes: 3, mesh_controls: [u]}"});
  EXPECT_TRUE(s.converged) << s.status;
}
