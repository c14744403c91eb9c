// IpoptSolver (engine/solver/ipopt_solver.hpp) on a hand-written NLP with a known solution:
// both Hessian modes, the iteration log and progress lines, the status of a stopped solve
// (iteration limit, stop flag), and options Ipopt rejects.
#include "engine/solver/ipopt_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.hpp"

using namespace dynopt;

namespace {

/// min (z0 - 1)^2 + (z1 - 2)^2  s.t.  z0 + z1 <= 2,  -5 <= z <= 5: the constraint binds at
/// z* = (0.5, 1.5), f* = 0.5, multiplier 1. Start (0, 0).
class Quadratic final : public Nlp {
 public:
  explicit Quadratic(bool hessian) : hessian_(hessian) {}
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 1; }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override {
    zl[0] = zl[1] = -5.0;
    zu[0] = zu[1] = 5.0;
    gl[0] = -1e20;
    gu[0] = 2.0;
  }
  void startPoint(double* z) const override { z[0] = z[1] = 0.0; }
  double objective(const double* z) override {
    return (z[0] - 1.0) * (z[0] - 1.0) + (z[1] - 2.0) * (z[1] - 2.0);
  }
  void gradient(const double* z, double* g) override {
    g[0] = 2.0 * (z[0] - 1.0);
    g[1] = 2.0 * (z[1] - 2.0);
  }
  void constraints(const double* z, double* g) override { g[0] = z[0] + z[1]; }
  const SparsityPattern& jacobianStructure() const override { return jac_; }
  void jacobianValues(const double*, double* v) override { v[0] = v[1] = 1.0; }
  bool hasHessian() const override { return hessian_; }
  const SparsityPattern& hessianStructure() const override { return hess_; }
  void hessianValues(const double*, double sigma, const double*, double* v) override {
    v[0] = v[1] = 2.0 * sigma;
  }

 private:
  bool hessian_;
  SparsityPattern jac_{{0, 0}, {0, 1}};
  SparsityPattern hess_{{0, 0}, {1, 1}};
};

IpoptOptions quiet(HessianMode h) {
  IpoptOptions o;
  o.hessian = h;
  o.progress = false;
  return o;
}

}  // namespace

TEST(IpoptSolver, SolvesTheQuadraticWithEitherHessian) {
  for (const HessianMode h : {HessianMode::Exact, HessianMode::LimitedMemory}) {
    Quadratic nlp(h == HessianMode::Exact);
    const NlpResult r = IpoptSolver(quiet(h)).solve(nlp);
    ASSERT_TRUE(r.converged()) << r.ipopt_message;
    EXPECT_EQ(r.status, SolveStatus::Converged);
    EXPECT_EQ(r.ipopt_message, "Solve_Succeeded");
    EXPECT_NEAR(r.z[0], 0.5, 1e-7);
    EXPECT_NEAR(r.z[1], 1.5, 1e-7);
    EXPECT_NEAR(r.objective, 0.5, 1e-7);
    ASSERT_EQ(r.lambda.size(), 1u);
    EXPECT_NEAR(r.lambda[0], 1.0, 1e-6);
    EXPECT_GT(r.iterations, 0);
    EXPECT_EQ(static_cast<int>(r.log.size()), r.iterations + 1);  // iteration 0 included
  }
}

TEST(IpoptSolver, ProgressLinesAndMonotoneBarrier) {
  Quadratic nlp(true);
  IpoptOptions o = quiet(HessianMode::Exact);
  o.progress = true;
  o.mu_strategy = MuStrategy::Monotone;
  IpoptSolver solver(o);
  std::vector<std::string> lines;
  solver.progress_sink = [&](const std::string& l) { lines.push_back(l); };
  const NlpResult r = solver.solve(nlp);
  ASSERT_TRUE(r.converged());
  ASSERT_EQ(lines.size(), r.log.size());
  EXPECT_EQ(lines.front().rfind("  iter    0  objective", 0), 0u) << lines.front();
}

TEST(IpoptSolver, StopsAtTheIterationLimitAndOnRequest) {
  Quadratic nlp(true);
  IpoptOptions o = quiet(HessianMode::Exact);
  o.max_iterations = 1;
  NlpResult r = IpoptSolver(o).solve(nlp);
  EXPECT_EQ(r.status, SolveStatus::MaxIterations);
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.z.size(), 2u);  // the last iterate is still returned
  stopRequested() = true;
  r = IpoptSolver(quiet(HessianMode::Exact)).solve(nlp);
  stopRequested() = false;
  EXPECT_EQ(r.status, SolveStatus::Interrupted);
  EXPECT_STREQ(toString(r.status), "interrupted");
}

TEST(IpoptSolver, RejectedOptionsAreInputErrors) {
  Quadratic nlp(true);
  IpoptOptions o = quiet(HessianMode::Exact);
  o.extra.items = {{"linear_solver", "ma27"}};
  EXPECT_THROW(IpoptSolver(o).solve(nlp), InputError);
  o.extra.items = {{"no_such_option", "1"}};
  EXPECT_THROW(IpoptSolver(o).solve(nlp), InputError);
  o.extra.items = {{"bound_push", "-1"}};  // out of Ipopt's range
  EXPECT_THROW(IpoptSolver(o).solve(nlp), InputError);
  Quadratic no_hessian(false);
  EXPECT_THROW(IpoptSolver(quiet(HessianMode::Exact)).solve(no_hessian), InputError);
}
