// Known-answer problems solved by single and multiple shooting with Ipopt (limited-memory
// Hessian) — the seed paper's method: 16 piecewise-linear control nodes, forward integration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/shooting.hpp"
#include "tests/support/shooting_problems.hpp"

using namespace dynopt;
using namespace dynopt::shooting_test;

namespace {

struct Solved {
  NlpResult r;
  double max_violation;
  double tf;
  Trajectory traj;
};

Solved solve(const Problem& p, int K, double rtol = 1e-8, double atol = 1e-10) {
  ShootingOptions o;
  o.intervals = K;
  o.rtol = rtol;
  o.atol = atol;
  ShootingTranscription st(p, o);
  Solved s;
  s.r = IpoptSolver(lbfgs()).solve(st.nlp());
  EXPECT_TRUE(s.r.converged()) << toString(s.r.status) << " " << s.r.ipopt_message;
  s.max_violation = st.maxViolation(s.r.z.data());
  s.tf = st.finalTime(s.r.z.data());
  s.traj = st.unpack(s.r.z.data());
  const auto stats = st.stats();
  std::printf("K=%d: objective %.10f, %d iterations, %.3f s, %ld evaluations (%ld failed), "
              "%ld CVODES steps, violation %.1e\n",
              K, s.r.objective, s.r.iterations, s.r.wall_seconds, stats.evaluations,
              stats.failed_evaluations, stats.integrator.steps, s.max_violation);
  return s;
}

}  // namespace

TEST(ShootingKnownAnswers, DoubleIntegratorMinimumEffort) {
  // u* = 6 - 12 t is linear, so 16 linear nodes represent it exactly: J* = 12.
  for (int K : {1, 4}) {
    const Solved s = solve(doubleIntegrator(), K);
    EXPECT_NEAR(s.r.objective, 12.0, 12.0 * 1e-6) << "K=" << K;
    EXPECT_LT(s.max_violation, 1e-6);
    // the control nodes lie on the analytic line
    for (int i = 0; i < s.traj.size(); i += 15)
      EXPECT_NEAR(s.traj.controls(i, 0), 6.0 - 12.0 * s.traj.time[i], 1e-3);
    EXPECT_NEAR(s.traj.states(s.traj.size() - 1, 0), 1.0, 1e-9);
  }
}

TEST(ShootingKnownAnswers, DoubleIntegratorPointConstraint) {
  // x(0.5) = 0.5 and v(0.5) = 1.5 hold on the optimum x = 3t^2 - 2t^3: J* stays 12. tau = 0.5 is
  // an interpolated output for K = 1 and K = 3 and a shooting-node variable for K = 4.
  ProblemBuilder b(tasks::makeDoubleIntegrator());
  const Problem base = doubleIntegrator();
  b.setTime(base.time);
  b.setBounds("x", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Final);
  b.addCost(base.costs[0]);
  const auto pl = base.pointLayout();
  b.addPointConstraint({"middle", 0.5,
                        makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}, {0.0, {{pl.x(1), 1.0}}}},
                                           "x_v"),
                        {0.5, 1.5}, {0.5, 1.5}});
  for (int K : {1, 3, 4}) {
    const Solved s = solve(b.build(), K);
    EXPECT_NEAR(s.r.objective, 12.0, 12.0 * 1e-6) << "K=" << K;
    EXPECT_LT(s.max_violation, 1e-6);
  }
}

TEST(ShootingKnownAnswers, BrachistochroneFreeTime) {
  // theta* = (pi/2) t / T is linear in t: exact with linear nodes. T* = sqrt(pi / g).
  const double T = std::sqrt(M_PI / 9.80665);
  for (int K : {1, 4}) {
    const Solved s = solve(brachistochrone(), K);
    EXPECT_NEAR(s.r.objective, T, 1e-4 * T) << "K=" << K;
    EXPECT_NEAR(s.tf, T, 1e-4 * T);
    EXPECT_LT(s.max_violation, 1e-6);
    EXPECT_NEAR(s.traj.controls(s.traj.size() - 1, 0), 0.5 * M_PI, 1e-2);
  }
}

TEST(ShootingKnownAnswers, GoddardRocket) {
  // COPS 3.0 optimum h(tf) = 1.01283 (bang-singular-bang thrust, 6 digits). Piecewise-linear
  // thrust cannot follow the switches exactly. Measured (bench_shooting nodes), single shooting:
  //   nodes   4: 1.0121264 (gap 6.9e-4)   8: 1.0127255 (1.0e-4)
  //          16: 1.0128267 (3.2e-6)      32: 1.0128354 (above the rounded COPS value)
  // so 16 nodes lose ~9e-6 against the 32-node value. Tolerance 2e-5 relative: 6x the measured
  // gap to the reference and 2x the loss against 32 nodes (room for integrator and Ipopt
  // tolerances), while 8 nodes (1.0e-4) or a broken endpoint/free-time chain would fail.
  const double h_cops = 1.01283;
  for (int K : {1, 4}) {
    const Solved s = solve(goddard(), K);
    const double h = -s.r.objective;
    std::printf("goddard K=%d: h(tf) = %.6f, tf = %.5f, relative gap to COPS %.2e\n", K, h, s.tf,
                (h_cops - h) / h_cops);
    EXPECT_NEAR(h, h_cops, 2e-5 * h_cops) << "K=" << K;
    EXPECT_NEAR(s.tf, 0.1987, 1e-3);
    EXPECT_LT(h, h_cops + 1e-5);  // a restricted control space cannot beat the optimum
    EXPECT_LT(s.max_violation, 1e-6);
    EXPECT_NEAR(s.traj.states(s.traj.size() - 1, 2), 0.6, 1e-6);
  }
}

TEST(ShootingKnownAnswers, MultipleShootingSurvivesWhereSingleShootingCannotStart) {
  // Guess: thrust 2.5 for 0.4 (twice the fuel there is). The single-shooting simulation burns
  // the rocket's mass towards zero and CVODES fails at the start point: Ipopt must stop cleanly.
  // Multiple shooting (K = 4) seeds what it can simulate, keeps bound midpoints beyond, and
  // converges; on the way one trial point fails to integrate and Ipopt cuts the step.
  auto plant = tasks::makeGoddard();
  ProblemBuilder b(plant);
  b.setTime({0.0, {0.05, 1.0}, 0.4});
  b.setBounds("h", {1.0, 1.0}, BoundsPart::Initial);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("m", {1.0, 1.0}, BoundsPart::Initial);
  b.setBounds("m", {0.6, 0.6}, BoundsPart::Final);
  b.setGuess("T", 2.5);
  const auto el = plant->endpointLayout();
  b.addCost({"height", -1.0, CostKind::Endpoint,
             makeLinearFunction(el.size(), {{0.0, {{el.xf(0), 1.0}}}}, "h_f")});
  const Problem p = b.build();
  {
    ShootingTranscription st(p, {});
    NlpResult r;
    ASSERT_NO_THROW(r = IpoptSolver(lbfgs()).solve(st.nlp()));
    EXPECT_FALSE(r.converged());
    EXPECT_GE(st.stats().failed_evaluations, 1);
    std::printf("single shooting: %s after %d iterations (%s)\n", toString(r.status),
                r.iterations, st.lastFailure().c_str());
  }
  ShootingOptions o;
  o.intervals = 4;
  ShootingTranscription st(p, o);
  const auto r = IpoptSolver(lbfgs()).solve(st.nlp());
  std::printf("multiple shooting K=4: %s, h(tf) %.7f, %d iterations, %ld of %ld evaluations "
              "failed\n",
              toString(r.status), -r.objective, r.iterations, st.stats().failed_evaluations,
              st.stats().evaluations);
  EXPECT_TRUE(r.converged()) << r.ipopt_message;
  EXPECT_NEAR(-r.objective, 1.01283, 2e-5 * 1.01283);
}


TEST(ShootingKnownAnswers, BrysonDenhamPathConstraint) {
  // J* = 4 (Bryson & Ho 1975, sec. 3.11, l = 1/9). The optimal u is piecewise linear with kinks
  // at t = 3l = 1/3 and 2/3, which are nodes of 16 equally spaced control nodes (j/15), so the
  // node parameterisation is exact; the path constraint x <= 1/9 is checked at 4 points per
  // shooting interval.
  ShootingOptions o;
  o.intervals = 15;
  o.path_points_per_interval = 4;
  ShootingTranscription st(known::brysonDenham(), o);
  const auto r = IpoptSolver(lbfgs()).solve(st.nlp());
  EXPECT_TRUE(r.converged()) << r.ipopt_message;
  EXPECT_NEAR(r.objective, 4.0, 4.0 * 1e-4);
  EXPECT_LT(st.maxViolation(r.z.data()), 1e-6);
}

TEST(ShootingKnownAnswers, PathConstraintAtFinalFreesTheLastSite) {
  // The same rows either way; without at_final the rows of the last site (tf) are unbounded.
  for (const bool at_final : {true, false}) {
    Problem p = known::brysonDenham();
    p.path_constraints[0].at_final = at_final;
    ShootingOptions o;
    o.intervals = 3;
    ShootingTranscription st(p, o);
    Nlp& nlp = st.nlp();
    const int n = nlp.numVariables(), m = nlp.numConstraints();
    std::vector<double> zl(n), zu(n), gl(m), gu(m);
    nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
    int bounded = 0, last = -1;
    for (int i = 0; i < m; ++i)
      if (nlp.constraintName(i).rfind("path/x_max", 0) == 0) {
        last = i;
        bounded += gu[i] < 1e19 ? 1 : 0;  // Ipopt's infinity is 1e19
      }
    ASSERT_GE(last, 0);
    EXPECT_EQ(bounded, at_final ? 4 : 3);  // sites: 3 interval starts and tf
    EXPECT_EQ(gu[last] < 1e19, at_final);
  }
}
