// Tied controls (ProblemBuilder::tieControls) and the control layout shared by collocation and
// shooting (engine/transcription/control_layout.hpp): the pairing rules, the free controls'
// bounds and interpolation weights, two tied double integrators against one (every
// transcription, both signs, with active bounds), FD derivatives of the assembled NLPs with ties,
// and guesses that name only the tied control.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include "engine/function/derivative_check.hpp"
#include "engine/transcription/collocation.hpp"
#include "engine/transcription/control_layout.hpp"
#include "engine/transcription/shooting.hpp"
#include "tests/support/example_problems.hpp"
#include "tests/support/integrators.hpp"
#include "tests/support/tight_solve.hpp"

using namespace dynopt;

namespace {

using Field = ControlTieError::Field;

/// The field of the ControlTieError that f throws (and checks its message holds `text`).
Field tieError(const std::function<void()>& f, const std::string& text) {
  try {
    f();
  } catch (const ControlTieError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    return e.field;
  }
  ADD_FAILURE() << "no ControlTieError (expected '" << text << "')";
  return Field::Tie;
}

// ---- transcriptions under test --------------------------------------------------------------

struct Method {
  const char* name;
  std::function<std::unique_ptr<Transcription>(const Problem&)> make;
  bool shooting;
};

std::vector<Method> methods() {
  auto colloc = [](CollocationScheme s, int N, ControlMode c) {
    return [=](const Problem& p) -> std::unique_ptr<Transcription> {
      CollocationOptions o;
      o.scheme = s;
      o.intervals = N;
      o.controls = c;
      o.control_nodes = 6;
      return std::make_unique<DirectCollocation>(p, o);
    };
  };
  auto shoot = [](int K) {
    return [=](const Problem& p) -> std::unique_ptr<Transcription> {
      ShootingOptions o;
      o.intervals = K;
      o.control_nodes = 6;
      return std::make_unique<ShootingTranscription>(p, o);
    };
  };
  using S = CollocationScheme;
  using C = ControlMode;
  return {{"trapezoidal", colloc(S::Trapezoidal, 20, C::MeshPoints), false},
          {"hermite_simpson", colloc(S::HermiteSimpson, 10, C::MeshPoints), false},
          {"trapezoidal_nodes", colloc(S::Trapezoidal, 20, C::Nodes), false},
          {"hermite_simpson_nodes", colloc(S::HermiteSimpson, 10, C::Nodes), false},
          {"single_shooting", shoot(1), true},
          {"multiple_shooting", shoot(4), true}};
}

using Solved = dynopt::testing::TightSolve;
Solved solve(Transcription& t, bool shooting) {
  return dynopt::testing::solveTight(t, shooting ? HessianMode::LimitedMemory : HessianMode::Exact);
}

/// One double integrator with twice the effort cost: the answer two tied integrators must give.
Problem oneIntegrator(Bounds u = {-50.0, 50.0}) {
  ProblemBuilder b(known::makeIntegrators({"a"}));
  const Problem di = known::doubleIntegrator();
  b.setTime(di.time);
  b.setBounds("x/a", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v/a", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x/a", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v/a", {0.0, 0.0}, BoundsPart::Final);
  b.setBounds("u/a", u);
  CostTerm c = di.costs[0];
  c.weight = 2.0;
  b.addCost(c);
  return b.build();
}

/// Start point perturbed by U(-amp, amp) (scaled units), clamped to the bounds.
std::vector<double> perturbedStart(Nlp& nlp, double amp) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> z(n), zl(n), zu(n), gl(m), gu(m);
  nlp.startPoint(z.data());
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-amp, amp);
  for (int j = 0; j < n; ++j) z[j] = std::clamp(z[j] + U(rng), zl[j], zu[j]);
  return z;
}

}  // namespace

// ---- pairing rules --------------------------------------------------------------------------

TEST(TiedControls, PairsByTheStarValue) {
  ProblemBuilder b(known::makeIntegrators({"a_r", "b_r", "a_l", "b_l"}));
  EXPECT_EQ(b.tieControls("u/*_r", "u/*_l", -1.0), 2);
  const auto& ties = b.current().control_ties;
  ASSERT_EQ(ties.size(), 2u);
  // controls: u/a_r 0, u/b_r 1, u/a_l 2, u/b_l 3
  EXPECT_EQ(ties[0].from, 0);
  EXPECT_EQ(ties[0].to, 2);
  EXPECT_EQ(ties[1].from, 1);
  EXPECT_EQ(ties[1].to, 3);
  EXPECT_EQ(ties[1].sign, -1.0);
  // names without a star tie one pair; one free control may drive several
  ProblemBuilder c(known::makeIntegrators({"a", "b", "c"}));
  EXPECT_EQ(c.tieControls("u/a", "u/b"), 1);
  EXPECT_EQ(c.tieControls("u/a", "u/c"), 1);
  const ControlLayout cl(c.build(), ControlLayout::Kind::Nodes, 3);
  EXPECT_EQ(cl.numFree(), 1);
  EXPECT_EQ(cl.numTied(), 2);
}

TEST(TiedControls, BadTiesAreRejectedAtTheirField) {
  auto plant = known::makeIntegrators({"a_r", "b_r", "c_r", "a_l", "b_l"});
  auto tie = [&](std::vector<std::array<const char*, 2>> pairs, double sign = 1.0) {
    return [=] {
      ProblemBuilder b(plant);
      for (const auto& [f, t] : pairs) b.tieControls(f, t, sign);
    };
  };
  EXPECT_EQ(tieError(tie({{"u/*_x", "u/*_l"}}), "no control matches 'u/*_x'"), Field::From);
  EXPECT_EQ(tieError(tie({{"u/*_r", "u/q*"}}), "no control matches 'u/q*'"), Field::To);
  // u/c_r has no left partner; seen from the other side, u/c_r lacks a source
  EXPECT_EQ(tieError(tie({{"u/*_r", "u/*_l"}}), "'u/c_r' has no partner"), Field::From);
  EXPECT_EQ(tieError(tie({{"u/*_l", "u/*_r"}}), "'u/c_r' has no partner"), Field::To);
  EXPECT_EQ(tieError(tie({{"u/a_r", "u/a_r"}}), "to itself"), Field::Tie);
  EXPECT_EQ(tieError(tie({{"u/*", "u/*"}}), "to itself"), Field::Tie);
  EXPECT_EQ(tieError(tie({{"u/a_r", "u/a_l"}, {"u/b_r", "u/a_l"}}), "tied twice"), Field::To);
  // chains: a tied control as a source, a source tied later
  EXPECT_EQ(tieError(tie({{"u/a_r", "u/a_l"}, {"u/a_l", "u/b_l"}}), "is itself tied"),
            Field::From);
  EXPECT_EQ(tieError(tie({{"u/a_r", "u/a_l"}, {"u/b_r", "u/a_r"}}), "source of a tie"),
            Field::To);
  EXPECT_EQ(tieError(tie({{"u/a_r", "u/a_l"}}, 2.0), "1 or -1"), Field::Sign);
  EXPECT_EQ(tieError(tie({{"u/*_*", "u/*_l"}}), "one '*'"), Field::From);
  EXPECT_EQ(tieError(tie({{"u/a?r", "u/a_l"}}), "one '*'"), Field::From);
  EXPECT_EQ(tieError(tie({{"u/*_r", "u/a_l"}}), "both hold one '*'"), Field::To);
}

TEST(TiedControls, BoundsMustIntersectThroughTheSign) {
  auto plant = known::makeIntegrators({"a", "b"});
  {
    ProblemBuilder b(plant);
    b.setBounds("u/a", {0.0, 1.0});
    b.setBounds("u/b", {2.0, 3.0});
    EXPECT_EQ(tieError([&] { b.tieControls("u/a", "u/b"); }, "do not intersect"), Field::Tie);
    EXPECT_TRUE(b.current().control_ties.empty());  // a refused tie leaves nothing behind
    // through the sign -1 the same pair is fine only for u/b in [-1, 0]
    EXPECT_EQ(tieError([&] { b.tieControls("u/a", "u/b", -1.0); }, "through the sign -1"),
              Field::Tie);
    b.setBounds("u/b", {-0.75, -0.25});
    EXPECT_EQ(b.tieControls("u/a", "u/b", -1.0), 1);
    const ControlLayout cl(b.build(), ControlLayout::Kind::Nodes, 2);
    EXPECT_EQ(cl.freeInfo(0).bounds.lower, 0.25);
    EXPECT_EQ(cl.freeInfo(0).bounds.upper, 0.75);
  }
  {  // initial and final bounds are intersected as well
    ProblemBuilder b(plant);
    b.setBounds("u/b", {1.0, 1.0}, BoundsPart::Final);
    b.setBounds("u/a", {0.0, 0.5}, BoundsPart::Final);
    EXPECT_EQ(tieError([&] { b.tieControls("u/a", "u/b"); }, "the final bounds"), Field::Tie);
  }
}

// ---- the layout ------------------------------------------------------------------------------

TEST(ControlLayout, FreeControlsSourcesAndVariables) {
  const Problem p = known::twoIntegrators(true, -1.0, {-5.0, 3.0});
  ControlLayout cl(p, ControlLayout::Kind::Nodes, 5);
  EXPECT_EQ(cl.numControls(), 2);
  EXPECT_EQ(cl.numFree(), 1);
  EXPECT_EQ(cl.numTied(), 1);
  EXPECT_EQ(cl.plantControl(0), 0);
  EXPECT_EQ(cl.freeIndex(1), 0);
  EXPECT_EQ(cl.sign(0), 1.0);
  EXPECT_EQ(cl.sign(1), -1.0);
  // u/b = -u/a in [-5, 3]  <=>  u/a in [-3, 5]
  EXPECT_EQ(cl.freeInfo(0).bounds.lower, -3.0);
  EXPECT_EQ(cl.freeInfo(0).bounds.upper, 5.0);
  EXPECT_EQ(cl.slotTau(), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  const VariableSpec v = cl.variable(2, 0);
  EXPECT_EQ(v.name, "u/a#node2");
  EXPECT_EQ(v.scale, 8.0);   // from the free bounds [-3, 5]
  EXPECT_EQ(v.offset, 1.0);
  EXPECT_EQ(v.guess, 1.0);   // bound midpoint
  EXPECT_EQ(ControlLayout(p, ControlLayout::Kind::Points, 3).variable(1, 0).name, "u/a@1");
  EXPECT_NE(cl.summary().find("1 free x 5 nodes, 1 tied"), std::string::npos) << cl.summary();
}

TEST(ControlLayout, LinearWeightsWithTheSign) {
  ControlLayout cl(known::twoIntegrators(true, -1.0), ControlLayout::Kind::Nodes, 5);
  for (int k = 0; k < 5; ++k) cl.addSlot(k, [&](const VariableSpec&) { return 100 + k; });
  auto expectTerms = [&](int c, double tau, std::vector<std::pair<int, double>> want) {
    const ControlTerms t = cl.terms(c, tau);
    ASSERT_EQ(t.count, static_cast<int>(want.size())) << "tau " << tau;
    for (int i = 0; i < t.count; ++i) {
      EXPECT_EQ(t.terms[i].var, want[i].first);
      EXPECT_NEAR(t.terms[i].weight, want[i].second, 1e-15);
    }
  };
  expectTerms(0, 0.0, {{100, 1.0}});
  expectTerms(0, 0.25, {{101, 1.0}});
  expectTerms(1, 0.25, {{101, -1.0}});
  expectTerms(0, 0.3, {{101, 0.8}, {102, 0.2}});
  expectTerms(1, 0.3, {{101, -0.8}, {102, -0.2}});
  expectTerms(1, 1.0, {{104, -1.0}});
  // at the time of every slot of a fine grid: that slot alone (k / (S-1) * (S-1) rounds)
  const int S = 2001;
  ControlLayout fine(known::twoIntegrators(false), ControlLayout::Kind::Points, S);
  for (int k = 0; k < S; ++k) fine.addSlot(k, [&](const VariableSpec&) { return k; });
  for (int k = 0; k < S; ++k) {
    const ControlTerms t = fine.terms(1, fine.slotTau()[k]);
    ASSERT_EQ(t.count, 1) << k;
    EXPECT_EQ(t.terms[0].var, k);
    EXPECT_EQ(t.terms[0].weight, 1.0);
  }
}

// ---- two tied integrators give the answer of one ---------------------------------------------

TEST(TiedControls, TwoTiedIntegratorsSolveLikeOne) {
  for (const auto& m : methods()) {
    const auto one = m.make(oneIntegrator());
    const Solved ref = solve(*one, m.shooting);
    const double tol = m.shooting ? 1e-6 : 1e-8;
    // J* = 24; the 6 linear nodes hold the optimal u = 6 - 12 t exactly, the trapezoidal rule
    // with 20 intervals is O(h^2) = 1 % off
    EXPECT_NEAR(ref.r.objective, 24.0, (m.shooting ? 1e-6 : 2e-2) * 24.0) << m.name;
    for (double sign : {1.0, -1.0}) {
      const auto two = m.make(known::twoIntegrators(true, sign));
      const Solved s = solve(*two, m.shooting);
      SCOPED_TRACE(std::string(m.name) + (sign > 0 ? " +1" : " -1"));
      EXPECT_NEAR(s.r.objective, ref.r.objective, tol * ref.r.objective);
      // no variables for u/b: the tied NLP only adds the states of the second integrator
      const int state_points = m.shooting ? (m.name == std::string("single_shooting") ? 1 : 4)
                                          : static_cast<int>(s.traj.size());
      EXPECT_EQ(s.variables, ref.variables + 2 * state_points);
      ASSERT_EQ(s.traj.size(), ref.traj.size());
      ASSERT_EQ(s.traj.controls.cols(), 2);
      for (int i = 0; i < s.traj.size(); ++i) {
        EXPECT_EQ(s.traj.controls(i, 1), sign * s.traj.controls(i, 0)) << i;  // exact
        EXPECT_NEAR(s.traj.controls(i, 0), ref.traj.controls(i, 0), m.shooting ? 1e-4 : 1e-6);
        EXPECT_NEAR(s.traj.states(i, 2), sign * s.traj.states(i, 0), 1e-7);  // x_b = sign x_a
      }
    }
    // the same problem untied: u/b = 0 and half the effort, so the tie above did something
    const auto free = m.make(known::twoIntegrators(false));
    EXPECT_NEAR(solve(*free, m.shooting).r.objective, 0.5 * ref.r.objective,
                1e-5 * ref.r.objective)
        << m.name;
  }
}

TEST(TiedControls, TheTiedControlsBoundsHoldForTheFreeOne) {
  // u/b = -u/a with u/b in [-5, 4]: u/a in [-4, 5] (the unconstrained u* = 6 - 12 t is not),
  // the answer of one integrator with u in [-4, 5]
  for (const auto& m : methods()) {
    SCOPED_TRACE(m.name);
    const Solved ref = solve(*m.make(oneIntegrator({-4.0, 5.0})), m.shooting);
    const Solved s = solve(*m.make(known::twoIntegrators(true, -1.0, {-5.0, 4.0})), m.shooting);
    const double unbounded = solve(*m.make(oneIntegrator()), m.shooting).r.objective;
    EXPECT_GT(ref.r.objective, 1.01 * unbounded);  // the bounds are active
    EXPECT_NEAR(s.r.objective, ref.r.objective, (m.shooting ? 1e-6 : 1e-8) * ref.r.objective);
    for (int i = 0; i < s.traj.size(); ++i) {
      EXPECT_GE(s.traj.controls(i, 0), -4.0 - 1e-9);
      EXPECT_LE(s.traj.controls(i, 0), 5.0 + 1e-9);
      EXPECT_GE(s.traj.controls(i, 1), -5.0 - 1e-9);
      EXPECT_LE(s.traj.controls(i, 1), 4.0 + 1e-9);
    }
  }
}

// ---- derivatives and guesses -----------------------------------------------------------------

TEST(TiedControls, AssembledNlpDerivativesMatchFiniteDifferences) {
  // gradient, Jacobian and (collocation) the exact Hessian with a negative-sign tie; the shooting
  // NLPs integrate tightly so that central differences resolve 1e-6
  for (const auto& m : methods()) {
    std::unique_ptr<Transcription> t;
    if (m.shooting) {
      ShootingOptions o;
      o.intervals = m.name == std::string("single_shooting") ? 1 : 3;
      o.control_nodes = 7;
      o.rtol = 1e-12;
      o.atol = 1e-14;
      t = std::make_unique<ShootingTranscription>(known::twoIntegrators(true, -1.0), o);
    } else {
      t = m.make(known::twoIntegrators(true, -1.0));
      EXPECT_TRUE(t->nlp().hasHessian()) << m.name;
    }
    const auto r = checkNlp(t->nlp(), perturbedStart(t->nlp(), 0.2), 2.5e-6, 1e-6);
    EXPECT_TRUE(r.ok(1e-6)) << m.name << ": " << r.max_error << " at " << r.worst << ", missing "
                            << r.missing;
    EXPECT_GT(r.checked, 0);
  }
}

TEST(TiedControls, AGuessOfTheTiedControlSeedsTheFreeOne) {
  // the guess names u/b only: u/a's variables start at sign * u_b(t)
  Trajectory g;
  g.time = {0.0, 2.0};  // another duration: mapped by normalised time
  g.control_names = {"u/b"};
  g.controls.resize(2, 1);
  g.controls << 2.0, -4.0;
  for (const auto& m : methods()) {
    auto t = m.make(known::twoIntegrators(true, -1.0));
    t->setGuess(g);
    std::vector<double> z(t->nlp().numVariables());
    t->nlp().startPoint(z.data());
    const Trajectory tr = t->unpack(z.data());
    for (int i = 0; i < tr.size(); ++i) {
      const double tau = tr.time[i];  // tf = 1
      EXPECT_NEAR(tr.controls(i, 1), 2.0 - 6.0 * tau, 1e-12) << m.name << " t " << tau;
      EXPECT_NEAR(tr.controls(i, 0), -(2.0 - 6.0 * tau), 1e-12) << m.name;
    }
  }
}
