// The stationarity report (engine/function/stationarity.hpp): the residual of the Lagrangian's
// gradient at a hand-computed point, its grouping by name, the violated constraints and bounds,
// and a point Ipopt converged to (residual at its tolerance).
#include "engine/function/stationarity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/solver/ipopt_solver.hpp"

using namespace dynopt;

namespace {

/// min (a0 - 1)^2 + (a1 - 2)^2 + 3 b  s.t.  c: a0 + a1 <= 2,  a0, a1 in [-5, 5],  b in [0, 1]:
/// the solution is a = (0.5, 1.5), b = 0 at its lower bound, lambda_c = 1, z_L(b) = 3.
class Small final : public Nlp {
 public:
  int numVariables() const override { return 3; }
  int numConstraints() const override { return 1; }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override {
    zl[0] = zl[1] = -5.0;
    zu[0] = zu[1] = 5.0;
    zl[2] = 0.0;
    zu[2] = 1.0;
    gl[0] = -1e20;
    gu[0] = 2.0;
  }
  void startPoint(double* z) const override { z[0] = z[1] = 0.0, z[2] = 0.5; }
  double objective(const double* z) override {
    return (z[0] - 1.0) * (z[0] - 1.0) + (z[1] - 2.0) * (z[1] - 2.0) + 3.0 * z[2];
  }
  void gradient(const double* z, double* g) override {
    g[0] = 2.0 * (z[0] - 1.0);
    g[1] = 2.0 * (z[1] - 2.0);
    g[2] = 3.0;
  }
  void constraints(const double* z, double* g) override { g[0] = z[0] + z[1]; }
  const SparsityPattern& jacobianStructure() const override { return jac_; }
  void jacobianValues(const double*, double* v) override { v[0] = v[1] = 1.0; }
  std::string variableName(int j) const override {
    return j == 2 ? std::string("b#node0") : "a@" + std::to_string(j);
  }
  std::string constraintName(int) const override { return "c"; }

 private:
  SparsityPattern jac_{{0, 0}, {0, 1}};
};

}  // namespace

TEST(Stationarity, ResidualOfAHandComputedPoint) {
  Small nlp;
  // r = grad f + J^T lambda - z_L + z_U at a = (2, 1), b = 1.2 (outside its upper bound),
  // lambda = 0.5, z_L = (0, 0, 1), z_U = (0, 0.25, 0): r = (2 + 0.5, -2 + 0.5 + 0.25, 3 - 1)
  const std::vector<double> z{2.0, 1.0, 1.2}, lam{0.5}, zl{0.0, 0.0, 1.0}, zu{0.0, 0.25, 0.0};
  const std::vector<double> r = stationarityResidual(nlp, z, lam, zl, zu);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[0], 2.5);
  EXPECT_DOUBLE_EQ(r[1], -1.25);
  EXPECT_DOUBLE_EQ(r[2], 2.0);

  const StationarityReport rep = stationarity(nlp, z, lam, zl, zu, 2);
  EXPECT_DOUBLE_EQ(rep.max_abs, 2.5);
  EXPECT_NEAR(rep.rms, std::sqrt((6.25 + 1.5625 + 4.0) / 3.0), 1e-15);
  ASSERT_EQ(rep.largest.size(), 2u);  // the top 2 variables, largest |r| first
  EXPECT_EQ(rep.largest[0].name, "a@0");
  EXPECT_EQ(rep.largest[1].name, "b#node0");
  EXPECT_DOUBLE_EQ(rep.largest[1].value, 2.0);
  ASSERT_EQ(rep.groups.size(), 2u);  // a (2 variables), b (a node variable)
  EXPECT_EQ(rep.groups[0].name, "a");
  EXPECT_EQ(rep.groups[0].count, 2);
  EXPECT_DOUBLE_EQ(rep.groups[0].value, 2.5);
  EXPECT_NEAR(rep.groups[0].share + rep.groups[1].share, 1.0, 1e-15);
  EXPECT_NEAR(rep.groups[1].share, 4.0 / 11.8125, 1e-15);
  // c = 3 > 2 by 1; b = 1.2 > 1 by 0.2
  ASSERT_EQ(rep.violations.size(), 2u);
  EXPECT_EQ(rep.violations[0].name, "c");
  EXPECT_DOUBLE_EQ(rep.violations[0].value, 1.0);
  EXPECT_EQ(rep.violations[1].name, "bound b#node0");
  EXPECT_EQ(rep.groups[1].name, "b");
  EXPECT_NEAR(rep.violations[1].value, 0.2, 1e-15);
}

TEST(Stationarity, SmallAtIpoptsSolutionAndNotAtItsStart) {
  Small nlp;
  IpoptOptions o;
  o.hessian = HessianMode::LimitedMemory;
  o.progress = false;
  o.tolerance = 1e-10;
  const NlpResult res = IpoptSolver(o).solve(nlp);
  ASSERT_TRUE(res.converged()) << res.ipopt_message;
  const StationarityReport at = stationarity(nlp, res.z, res.lambda, res.z_lower, res.z_upper);
  EXPECT_LT(at.max_abs, 1e-8);
  for (const auto& v : at.violations)  // Ipopt relaxes bounds by 1e-8 (bound_relax_factor)
    EXPECT_LT(v.value, 1e-7) << v.name;
  EXPECT_NEAR(res.z_lower[2], 3.0, 1e-6);  // the bound multiplier carries the cost's slope

  const std::vector<double> start{0.0, 0.0, 0.5}, none(3, 0.0);
  const StationarityReport st = stationarity(nlp, start, {0.0}, none, none);
  EXPECT_DOUBLE_EQ(st.max_abs, 4.0);  // df/da1 at a1 = 0
  EXPECT_EQ(st.largest.front().name, "a@1");
}

TEST(Stationarity, SizesMustMatch) {
  Small nlp;
  const std::vector<double> z(3, 0.0), zb(3, 0.0);
  EXPECT_THROW(stationarity(nlp, z, {}, zb, zb), InternalError);
  EXPECT_THROW(stationarity(nlp, {0.0}, {0.0}, zb, zb), InternalError);
}
