// Known-answer optimal-control problems solved by direct collocation (engine/transcription/
// collocation.hpp), built in C++; the assembled NLP's derivatives are in affine_nlp_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/ocp/functions.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/collocation.hpp"
#include "tests/support/example_problems.hpp"

using namespace dynopt;

namespace {
using known::brachistochrone;
using known::brysonDenham;
using known::doubleIntegrator;
using known::goddard;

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

TEST(Goddard, CollocationReachesCopsOptimum) {
  // With the BFGS limited-memory update Ipopt crawls along Goddard's singular arc (3000
  // iterations at J = -1.0123); the SR1 update with the monotone barrier converges in ~60-80.
  const Problem p = goddard();
  for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson})
    for (auto h : {HessianMode::Exact, HessianMode::LimitedMemory}) {
      DirectCollocation dc(p, {s, 100});
      IpoptOptions o = tight(h);
      o.tolerance = h == HessianMode::Exact ? 1e-8 : 1e-6;
      o.bound_relax_factor = 1e-8;
      if (h == HessianMode::LimitedMemory) {
        o.mu_strategy = MuStrategy::Monotone;
        o.extra.items.emplace_back("limited_memory_update_type", "sr1");
        o.max_iterations = 500;
      }
      const auto r = IpoptSolver(o).solve(dc.nlp());
      EXPECT_TRUE(r.converged()) << r.ipopt_message << " scheme " << static_cast<int>(s)
                                 << " hessian " << static_cast<int>(h);
      EXPECT_NEAR(-r.objective, 1.01283, 1e-4 * 1.01283);
    }
}

TEST(BrysonDenham, PathConstrainedOptimum) {
  const Problem p = brysonDenham();
  for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson})
    for (auto h : {HessianMode::Exact, HessianMode::LimitedMemory}) {
      const double J = solveObjective(p, s, 100, h);
      EXPECT_NEAR(J, 4.0, 4.0 * 2e-3) << static_cast<int>(s) << " " << static_cast<int>(h);
    }
}

TEST(PointConstraint, InteriorEventIsImposed) {
  // Double integrator from rest at x = 0 back to rest at x = 0 in 1 s, forced through
  // x(0.5) = 1. The problem is convex and symmetric about t = 0.5, so v(0.5) = 0 and each half
  // is a rest-to-rest transfer of d = 1 in T = 0.5 s with J = 12 d^2 / T^3 = 96: J* = 192.
  auto plant = tasks::makeDoubleIntegrator();
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("?", {0.0, 0.0}, BoundsPart::Initial);  // x and v (not the control u)
  b.setBounds("?", {0.0, 0.0}, BoundsPart::Final);
  b.setBounds("u", {-1e3, 1e3}, BoundsPart::Initial);
  b.setBounds("u", {-1e3, 1e3}, BoundsPart::Final);
  b.setBounds("u", {-1e3, 1e3});
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}}, 2.0, 0.0, "u^2")});
  b.addPointConstraint({"x_mid", 0.5, makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}}, "x"),
                        {1.0}, {1.0}});
  const Problem p = b.build();
  EXPECT_NEAR(solveObjective(p, CollocationScheme::HermiteSimpson, 20, HessianMode::Exact), 192.0,
              192.0 * 1e-8);
  EXPECT_THROW(DirectCollocation(p, {CollocationScheme::Trapezoidal, 7}), InputError);
}

TEST(PathConstraintAtFinal, LeftOutAtTheLastMeshPointOnly) {
  // Rest-to-rest transfer x: 0 -> 1 with the path bound x <= 0.5. Imposed at every mesh point
  // it contradicts x(tf) = 1 (infeasible); with at_final = false it holds at points 0..N-1 and
  // the last interval makes the rest of the transfer.
  for (const bool at_final : {true, false}) {
    Problem p = known::doubleIntegrator();
    const auto pl = p.plant->pointLayout();
    PathConstraint pc{"x_max", makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}}, "x"),
                      {-kInf}, {0.5}};
    pc.at_final = at_final;
    p.path_constraints.push_back(pc);
    const int N = 5;  // the last interval (0.2 s) covers x: 0.5 -> 1 within |u| <= 50
    DirectCollocation dc(p, {CollocationScheme::Trapezoidal, N});
    DirectCollocation plain(known::doubleIntegrator(), {CollocationScheme::Trapezoidal, N});
    EXPECT_EQ(dc.nlp().numConstraints(), plain.nlp().numConstraints() + (at_final ? N + 1 : N));
    IpoptOptions o = tight(HessianMode::Exact);
    o.max_iterations = 200;
    const auto r = IpoptSolver(o).solve(dc.nlp());
    if (at_final) {
      EXPECT_FALSE(r.converged());
      continue;
    }
    ASSERT_TRUE(r.converged()) << r.ipopt_message;
    const Trajectory t = dc.unpack(r.z.data());
    for (int k = 0; k < N; ++k) EXPECT_LE(t.states(k, 0), 0.5 + 1e-7) << "point " << k;
    EXPECT_NEAR(t.states(N, 0), 1.0, 1e-7);
  }
}
