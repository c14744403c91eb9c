// Known-answer problems solved by single and multiple shooting with Ipopt (limited-memory
// Hessian) — the seed paper's method: 16 piecewise-linear control nodes, forward integration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/shooting.hpp"
#include "tests/engine/shooting/shooting_problems.hpp"

using namespace dynopt;
using namespace dynopt::shooting_test;

namespace {

IpoptOptions lbfgs() {
  IpoptOptions o;
  o.hessian = HessianMode::LimitedMemory;
  o.tolerance = 1e-9;
  o.bound_relax_factor = 0.0;
  o.progress = false;
  o.max_iterations = 1000;
  return o;
}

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
    EXPECT_NEAR(s.traj.states(s.traj.size() - 1, 0), 1.0, 1e-7);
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
  // COPS 3.0 optimum h(tf) = 1.01283 (bang-singular-bang thrust). 16 linear thrust nodes cannot
  // follow the switches, so shooting lands slightly below; see the tolerance below.
  const double h_cops = 1.01283;
  for (int K : {1, 4}) {
    const Solved s = solve(goddard(), K);
    const double h = -s.r.objective;
    std::printf("goddard K=%d: h(tf) = %.6f, tf = %.5f, relative gap to COPS %.2e\n", K, h, s.tf,
                (h_cops - h) / h_cops);
    EXPECT_NEAR(h, h_cops, 2e-3 * h_cops) << "K=" << K;
    EXPECT_LT(h, h_cops + 1e-5);  // a restricted control space cannot beat the optimum
    EXPECT_LT(s.max_violation, 1e-6);
    EXPECT_NEAR(s.traj.states(s.traj.size() - 1, 2), 0.6, 1e-6);
  }
}
