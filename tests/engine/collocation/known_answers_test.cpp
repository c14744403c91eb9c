// Known-answer optimal-control problems solved by direct collocation, built in C++.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/ocp/functions.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/collocation.hpp"
#include "tasks/examples/example_plants.hpp"

using namespace dynopt;

namespace {

Problem doubleIntegrator() {
  auto plant = tasks::makeDoubleIntegrator();
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Final);
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}}, 2.0, 0.0, "u^2")});
  return b.build();
}

Problem brachistochrone() {
  auto plant = tasks::makeBrachistochrone();
  ProblemBuilder b(plant);
  b.setTime({0.0, {0.1, 2.0}, 0.5});
  b.setBounds("*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("theta", {-0.5 * M_PI, M_PI}, BoundsPart::Initial);
  b.setBounds("x", {1.0, 1.0}, BoundsPart::Final);
  const auto el = plant->endpointLayout();
  b.addCost({"time", 1.0, CostKind::Endpoint,
             makeLinearFunction(el.size(), {{0.0, {{el.tf(), 1.0}}}}, "tf")});
  return b.build();
}

IpoptOptions tight(HessianMode h) {
  IpoptOptions o;
  o.hessian = h;
  o.tolerance = 1e-11;
  o.bound_relax_factor = 0.0;
  o.progress = false;
  o.max_iterations = 3000;
  return o;
}

double solveObjective(const Problem& p, CollocationScheme s, int N, HessianMode h,
                      int* iters = nullptr) {
  DirectCollocation dc(p, {s, N});
  const auto r = IpoptSolver(tight(h)).solve(dc.nlp());
  EXPECT_TRUE(r.converged()) << r.ipopt_message;
  if (iters) *iters = r.iterations;
  return r.objective;
}

}  // namespace

TEST(DoubleIntegrator, TrapezoidalSecondOrder) {
  const Problem p = doubleIntegrator();
  double err[3];
  const int Ns[3] = {50, 500, 5000};
  for (int k = 0; k < 3; ++k) {
    const double J = solveObjective(p, CollocationScheme::Trapezoidal, Ns[k], HessianMode::Exact);
    err[k] = std::abs(J - 12.0) / 12.0;
  }
  EXPECT_LT(err[0], 2e-3);
  // O(h^2): error falls by 100 per 10x mesh refinement (allow 70..130)
  EXPECT_GT(err[0] / err[1], 70.0);
  EXPECT_LT(err[0] / err[1], 130.0);
  EXPECT_GT(err[1] / err[2], 70.0);
  EXPECT_LT(err[1] / err[2], 130.0);
}

TEST(DoubleIntegrator, HermiteSimpsonExact) {
  const Problem p = doubleIntegrator();
  for (int N : {10, 50}) {
    EXPECT_NEAR(solveObjective(p, CollocationScheme::HermiteSimpson, N, HessianMode::Exact), 12.0,
                12.0 * 1e-8);
  }
}

TEST(DoubleIntegrator, LimitedMemoryConverges) {
  const Problem p = doubleIntegrator();
  EXPECT_NEAR(solveObjective(p, CollocationScheme::HermiteSimpson, 50, HessianMode::LimitedMemory),
              12.0, 1e-6);
}

TEST(Brachistochrone, BothSchemesReachAnalyticTime) {
  // final y free: the optimal cycloid ends horizontally, x_f = pi R, T = sqrt(pi / g)
  const double T = std::sqrt(M_PI / 9.80665);
  const Problem p = brachistochrone();
  for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson})
    for (auto h : {HessianMode::Exact, HessianMode::LimitedMemory}) {
      const double J = solveObjective(p, s, s == CollocationScheme::Trapezoidal ? 200 : 50, h);
      EXPECT_NEAR(J, T, 1e-4 * T) << static_cast<int>(s) << " " << static_cast<int>(h);
    }
}

#include "engine/function/derivative_check.hpp"
#include <random>

TEST(Derivatives, AssembledNlpMatchesFiniteDifferences) {
  for (const Problem& p : {doubleIntegrator(), brachistochrone()})
    for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson}) {
      DirectCollocation dc(p, {s, 6});
      std::vector<double> z(dc.nlp().numVariables());
      dc.nlp().startPoint(z.data());
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(-0.3, 0.3);
      for (auto& v : z) v += U(rng);
      const auto r = checkNlp(dc.nlp(), z);
      EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    }
}
