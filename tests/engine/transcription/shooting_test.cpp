// The shooting NLP: derivatives against central differences, structure, caching, failures,
// unpack / setGuess round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/function/derivative_check.hpp"
#include "engine/transcription/shooting.hpp"
#include "tests/support/shooting_problems.hpp"

using namespace dynopt;
using namespace dynopt::shooting_test;

namespace {

/// Start point perturbed by U(-amp, amp) in scaled units, clamped to the variable bounds.
std::vector<double> perturbedStart(Nlp& nlp, double amp, unsigned seed) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> z(n), zl(n), zu(n), gl(m), gu(m);
  nlp.startPoint(z.data());
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-amp, amp);
  for (int j = 0; j < n; ++j) z[j] = std::clamp(z[j] + U(rng), zl[j], zu[j]);
  return z;
}

/// Central-difference step (scaled units). The worst entries are d(.)/dh of the Goddard rocket,
/// whose drag exp(-500 (h - 1)) makes the O(step^2) truncation error of the oracle itself
/// 3.4e-6, 8.6e-7, 2.2e-7, 5.6e-8 at steps 2e-5, 1e-5, 5e-6, 2.5e-6 (quartering exactly), so the
/// residual is the oracle's, not the sensitivities'; integration noise (rtol 1e-12 / step)
/// stays below 1e-6 at this step.
constexpr double kStep = 2.5e-6;

struct Case {
  const char* name;
  Problem problem;
  double amp;
};

std::vector<Case> cases() {
  return {{"double_integrator", doubleIntegrator(), 0.1},
          {"brachistochrone", brachistochrone(), 0.1},
          {"goddard", goddard(), 0.03},
          {"pendulum_everything", pendulumEverything(), 0.1}};
}

}  // namespace

TEST(ShootingNlp, DerivativesMatchFiniteDifferences) {
  // Tight integration (rtol 1e-12) so that central differences resolve 1e-6.
  for (const auto& c : cases())
    for (int K : {1, 3, 4}) {
      ShootingOptions o;
      o.intervals = K;
      o.control_nodes = 7;  // 6 node intervals: K = 3 aligns with nodes, K = 4 does not
      o.rtol = 1e-12;
      o.atol = 1e-14;
      o.path_points_per_interval = 2;
      ShootingTranscription st(c.problem, o);
      const auto z = perturbedStart(st.nlp(), c.amp, 5);
      const auto r = checkNlp(st.nlp(), z, kStep, 1e-6);
      std::printf("%-20s K=%d: %d entries, max relative error %.2e, missing %d (worst %s)\n",
                  c.name, K, r.checked, r.max_error, r.missing, r.worst.c_str());
      EXPECT_TRUE(r.ok(1e-6)) << c.name << " K=" << K << ": " << r.max_error << " at " << r.worst
                              << ", missing " << r.missing;
      EXPECT_TRUE(st.lastFailure().empty()) << st.lastFailure();
    }
}

TEST(ShootingNlp, SixteenNodesFreeTimeDerivatives) {
  // The configuration of the known-answer tests (16 nodes), single and multiple shooting.
  for (int K : {1, 4}) {
    ShootingOptions o;
    o.intervals = K;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    ShootingTranscription st(goddard(), o);
    const auto z = perturbedStart(st.nlp(), 0.03, 9);
    const auto r = checkNlp(st.nlp(), z, kStep, 1e-6);
    std::printf("goddard 16 nodes K=%d: max relative error %.2e (worst %s)\n", K, r.max_error,
                r.worst.c_str());
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << ", missing " << r.missing;
  }
}

TEST(ShootingNlp, LayoutAndStructure) {
  ShootingOptions o;
  o.intervals = 4;
  ShootingTranscription st(goddard(), o);
  Nlp& nlp = st.nlp();
  // tf + 4 x 3 states + 16 thrust nodes
  EXPECT_EQ(nlp.numVariables(), 1 + 12 + 16);
  // 3 x 3 defects + final rows for h, v, m (all have finite bounds)
  EXPECT_EQ(nlp.numConstraints(), 9 + 3);
  EXPECT_FALSE(nlp.hasHessian());
  EXPECT_EQ(nlp.variableName(0), "time/final");
  EXPECT_EQ(nlp.constraintName(0), "defect/h@0");
  // defect rows of interval 0: x_1 (1) + theta = x_0 (3), nodes 0..5 (tau 0.25 = 3.75/15), tf
  int row0 = 0;
  for (const auto& [r, c] : nlp.jacobianStructure()) row0 += r == 0;
  EXPECT_EQ(row0, 1 + 3 + 5 + 1);
  EXPECT_NE(st.layoutSummary().find("multiple shooting, 4 intervals"), std::string::npos);
}

TEST(ShootingNlp, CachesOneIntegrationPerPoint) {
  ShootingOptions o;
  o.intervals = 2;
  ShootingTranscription st(brachistochrone(), o);
  Nlp& nlp = st.nlp();
  std::vector<double> z(nlp.numVariables()), g(nlp.numConstraints()), grad(z.size()),
      jac(nlp.jacobianStructure().size());
  nlp.startPoint(z.data());
  nlp.objective(z.data());
  nlp.constraints(z.data(), g.data());
  nlp.gradient(z.data(), grad.data());
  nlp.jacobianValues(z.data(), jac.data());
  EXPECT_EQ(st.stats().evaluations, 1);
  EXPECT_EQ(st.stats().integrator.integrations, 2);  // one per interval
  z[0] += 1e-3;
  nlp.objective(z.data());
  EXPECT_EQ(st.stats().evaluations, 2);
}

TEST(ShootingNlp, FailedIntegrationGivesNaNNotException) {
  ShootingTranscription st(goddard(), {});
  Nlp& nlp = st.nlp();
  std::vector<double> z(nlp.numVariables()), g(nlp.numConstraints());
  nlp.startPoint(z.data());
  // zero thrust on every node and the longest flight: the rocket falls and the drag explodes
  for (int j = 1; j < nlp.numVariables(); ++j)
    if (nlp.variableName(j).rfind("T#node", 0) == 0) z[j] = -0.5;
  z[0] = 0.5;  // tf = 1
  double f = 0.0;
  EXPECT_NO_THROW(f = nlp.objective(z.data()));
  EXPECT_TRUE(std::isnan(f));
  nlp.constraints(z.data(), g.data());
  EXPECT_TRUE(std::isnan(g[0]));
  EXPECT_FALSE(st.lastFailure().empty());
  std::printf("failure reported: %s\n", st.lastFailure().c_str());
  EXPECT_TRUE(std::isinf(st.maxViolation(z.data())));
  EXPECT_EQ(st.stats().failed_evaluations, 1);
}

TEST(ShootingNlp, MultipleShootingStartsContinuous) {
  // interior shooting-node states start from a simulation of the start controls
  ShootingOptions o;
  o.intervals = 4;
  ShootingTranscription st(goddard(), o);
  Nlp& nlp = st.nlp();
  std::vector<double> z(nlp.numVariables()), g(nlp.numConstraints());
  nlp.startPoint(z.data());
  nlp.constraints(z.data(), g.data());
  for (int i = 0; i < 9; ++i) EXPECT_LT(std::abs(g[i]), 1e-6) << nlp.constraintName(i);
  // a guess naming only the controls re-seeds the states by simulating those controls
  Trajectory guess;
  guess.time = {0.0, 0.18};
  guess.control_names = {"T"};
  guess.controls.resize(2, 1);
  guess.controls << 1.3, 0.9;
  st.setGuess(guess);
  nlp.startPoint(z.data());
  nlp.constraints(z.data(), g.data());
  EXPECT_NEAR(st.finalTime(z.data()), 0.18, 1e-15);
  EXPECT_NEAR(z[nlp.numVariables() - 1], (0.9 - 1.75) / 3.5, 1e-15);  // last thrust node
  for (int i = 0; i < 9; ++i) EXPECT_LT(std::abs(g[i]), 1e-6) << nlp.constraintName(i);
}

TEST(ShootingNlp, UnpackAndGuessRoundTrip) {
  ShootingOptions o;
  o.intervals = 3;
  ShootingTranscription st(goddard(), o);
  Nlp& nlp = st.nlp();
  std::vector<double> z(nlp.numVariables());
  nlp.startPoint(z.data());
  const Trajectory tr = st.unpack(z.data());
  EXPECT_EQ(tr.size(), 10 * 15 + 1);  // the shooting nodes 1/3, 2/3 fall on the fine grid
  EXPECT_NEAR(tr.time.back(), 0.2, 1e-15);
  for (int i = 1; i < tr.size(); ++i) EXPECT_GT(tr.time[i], tr.time[i - 1]);
  EXPECT_TRUE(tr.states.allFinite());
  EXPECT_DOUBLE_EQ(tr.controls(0, 0), 1.0);
  // the re-integrated final state is bit-identical to the NLP's (final-state rows are Phi / s)
  std::vector<double> g(nlp.numConstraints());
  nlp.constraints(z.data(), g.data());
  const int fin = nlp.numConstraints() - 3;
  EXPECT_EQ(nlp.constraintName(fin + 2), "final/m");
  EXPECT_EQ(tr.states(tr.size() - 1, 2), g[fin + 2] * 0.5);  // m scale: bounds [0.5, 1]
  EXPECT_EQ(tr.states(tr.size() - 1, 0), g[fin] * 1.0);      // h scale: bounds [1, 2]
  // Multiple shooting seeded with a single-shooting simulation of the same controls starts
  // (almost) continuous: its defects are only integration differences.
  ShootingTranscription single(goddard(), {});
  std::vector<double> z1(single.nlp().numVariables());
  single.nlp().startPoint(z1.data());
  const Trajectory sim = single.unpack(z1.data());
  ShootingTranscription multi(goddard(), o);
  multi.setGuess(sim);
  std::vector<double> zm(multi.nlp().numVariables()), gm(multi.nlp().numConstraints());
  multi.nlp().startPoint(zm.data());
  multi.nlp().constraints(zm.data(), gm.data());
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(gm[i]), 1e-6) << multi.nlp().constraintName(i);
}

TEST(ShootingNlp, ThreadsGiveBitIdenticalResults) {
  // intervals integrated by 3 threads (5 intervals: uneven shares) against 1 thread, at a
  // perturbed point of every test problem: objective, constraints, gradient and Jacobian agree
  // bit for bit, and the counters add up over the threads
  for (auto& c : cases()) {
    ShootingOptions o1;
    o1.intervals = 5;
    ShootingOptions o3 = o1;
    o3.threads = 3;
    ShootingTranscription s1(c.problem, o1), s3(c.problem, o3);
    Nlp &a = s1.nlp(), &b = s3.nlp();
    const std::vector<double> z = perturbedStart(a, c.amp, 11);
    const int n = a.numVariables(), m = a.numConstraints();
    const size_t nj = a.jacobianStructure().size();
    std::vector<double> ga(m), gb(m), da(n), db(n), ja(nj), jb(nj);
    const double fa = a.objective(z.data()), fb = b.objective(z.data());
    a.constraints(z.data(), ga.data());
    b.constraints(z.data(), gb.data());
    a.gradient(z.data(), da.data());
    b.gradient(z.data(), db.data());
    a.jacobianValues(z.data(), ja.data());
    b.jacobianValues(z.data(), jb.data());
    EXPECT_EQ(fa, fb) << c.name;
    EXPECT_EQ(ga, gb) << c.name;
    EXPECT_EQ(da, db) << c.name;
    EXPECT_EQ(ja, jb) << c.name;
    EXPECT_EQ(s3.stats().integrator.integrations, 5) << c.name;
    EXPECT_EQ(s1.stats().integrator.steps, s3.stats().integrator.steps) << c.name;
  }
}

TEST(ShootingNlp, ThreadedFailureGivesNaNNotException) {
  // a CVODES failure in a worker thread is reported like one in the calling thread
  ShootingOptions o;
  o.intervals = 4;
  o.threads = 2;
  ShootingTranscription st(goddard(), o);
  Nlp& nlp = st.nlp();
  std::vector<double> z(nlp.numVariables());
  nlp.startPoint(z.data());
  for (int j = 1; j < nlp.numVariables(); ++j)
    if (nlp.variableName(j).rfind("T#node", 0) == 0) z[j] = -0.5;
  z[0] = 0.5;
  double f = 0.0;
  EXPECT_NO_THROW(f = nlp.objective(z.data()));
  EXPECT_TRUE(std::isnan(f));
  EXPECT_FALSE(st.lastFailure().empty());
  EXPECT_EQ(st.stats().failed_evaluations, 1);
}
