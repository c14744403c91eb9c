// The finite-difference oracle (engine/function/derivative_check.hpp) flags wrong and
// undeclared derivatives.
#include "engine/function/derivative_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dynopt;

TEST(DerivativeCheck, DetectsWrongAndUndeclaredDerivatives) {
  // A function whose declared sparsity misses a dependence must be flagged.
  struct Bad final : PointFunction {
    Bad() : PointFunction("bad", 2, 1) { setJacobianSparsity({{0, 0}}); }
    void doEval(FunctionWorkspace*, const double* w, double* y) const override {
      y[0] = w[0] * w[1];
    }
    void doEvalJacobian(FunctionWorkspace*, const double* w, double* y,
                        double* j) const override {
      y[0] = w[0] * w[1];
      j[0] = w[1] * 1.01;  // wrong by 1 %
    }
  } bad;
  const auto r = checkPointFunction(bad, {0.5, 2.0});
  EXPECT_FALSE(r.ok(1e-6));
  EXPECT_EQ(r.missing, 1);
  EXPECT_GT(r.max_error, 1e-3);
}

namespace {

/// y = tanh(w0 / eps) * (1 + w1): a smooth switch of width eps (like the metabolic models'
/// velocity switch), with an exact Jacobian and a `bias` (relative) on dy/dw0.
struct Switch final : PointFunction {
  double eps, bias;
  Switch(double e, double b) : PointFunction("switch", 2, 1), eps(e), bias(b) {
    setDenseSparsity();
  }
  void doEval(FunctionWorkspace*, const double* w, double* y) const override {
    y[0] = std::tanh(w[0] / eps) * (1 + w[1]);
  }
  void doEvalJacobian(FunctionWorkspace*, const double* w, double* y, double* j) const override {
    const double t = std::tanh(w[0] / eps);
    y[0] = t * (1 + w[1]);
    j[0] = (1 - t * t) / eps * (1 + w[1]) * (1 + bias);
    j[1] = t;
  }
};

}  // namespace

TEST(DerivativeCheck, RichardsonSweepResolvesSharpSwitchesThatCentralDifferencesMiss) {
  // width 2e-4 at w0 = 0.3 eps: the central difference at h = 1e-6 is off by ~1e-5 (truncation,
  // h^2 f''' / 6), the exact Jacobian is right, and the sweep says so
  const Switch f(2e-4, 0.0);
  const std::vector<double> w = {0.6e-4, 0.5};
  DerivativeCheckOptions central_only;
  central_only.sweep = false;
  const auto r1 = checkPointFunction(f, w, central_only);
  EXPECT_GT(r1.max_error, 1e-6) << "the test needs a case plain central differences miss";
  const auto r = checkPointFunction(f, w);
  EXPECT_TRUE(r.ok(1e-6)) << r.worst;
  EXPECT_LT(r.max_error, 1e-8) << r.worst;
  EXPECT_GE(r.refined, 1);
  EXPECT_EQ(r.wrong, 0);
  ASSERT_FALSE(r.largest_central_errors.empty());
  EXPECT_GT(r.largest_central_errors.front().first, 1e-6);
  EXPECT_EQ(r.verdict(1e-6), "ok");
}

TEST(DerivativeCheck, SmallAnalyticErrorsAreCalledWrongNotUnresolved) {
  // 1e-5 relative error in dy/dw0: beyond any FD doubt after the sweep
  for (double eps : {2e-4, 1.0}) {
    const Switch f(eps, 1e-5);
    const auto r = checkPointFunction(f, {0.3 * eps, 0.5});
    EXPECT_FALSE(r.ok(1e-6)) << eps;
    EXPECT_EQ(r.wrong, 1) << eps << ": " << r.worst;
    EXPECT_EQ(r.unresolved, 0) << eps;
    EXPECT_GT(r.max_error, 5e-6) << eps;
    EXPECT_NE(r.verdict(1e-6).find("analytic derivative disagrees"), std::string::npos);
  }
}

TEST(DerivativeCheck, NoiseTheDifferencesCannotResolveIsReportedAsSuch) {
  // y = w + 1e-4 sin(1e7 w): noise of amplitude 1e-4 on the smooth part, whose derivative 1 is
  // declared; no step resolves the derivative to 1e-6, and the check says it cannot decide
  struct Noisy final : PointFunction {
    Noisy() : PointFunction("noisy", 1, 1) { setDenseSparsity(); }
    void doEval(FunctionWorkspace*, const double* w, double* y) const override {
      y[0] = w[0] + 1e-4 * std::sin(1e7 * w[0]);
    }
    void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                        double* j) const override {
      doEval(ws, w, y);
      j[0] = 1.0;
    }
  } f;
  const auto r = checkPointFunction(f, {0.3});
  EXPECT_FALSE(r.ok(1e-6));
  EXPECT_EQ(r.unresolved, 1) << r.worst;
  EXPECT_EQ(r.wrong, 0) << r.worst;
  EXPECT_NE(r.verdict(1e-6).find("cannot resolve"), std::string::npos) << r.verdict(1e-6);
}

TEST(DerivativeCheck, ColumnSamplingChecksEveryStrideThColumn) {
  struct Sum final : PointFunction {
    Sum() : PointFunction("sum", 5, 1) { setDenseSparsity(); }
    void doEval(FunctionWorkspace*, const double* w, double* y) const override {
      y[0] = w[0] + 2 * w[1] + 3 * w[2] + 4 * w[3] + 5 * w[4];
    }
    void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                        double* j) const override {
      doEval(ws, w, y);
      for (int k = 0; k < 5; ++k) j[k] = k + 1;
      j[3] = 0.0;  // wrong, only in column 3
    }
  } f;
  DerivativeCheckOptions o;
  o.column_stride = 2;
  auto r = checkPointFunction(f, {1, 1, 1, 1, 1}, o);  // columns 0, 2, 4
  EXPECT_EQ(r.columns, 3);
  EXPECT_EQ(r.total_columns, 5);
  EXPECT_TRUE(r.ok(1e-6)) << r.worst;
  o.column_offset = 1;  // columns 1, 3
  r = checkPointFunction(f, {1, 1, 1, 1, 1}, o);
  EXPECT_EQ(r.columns, 2);
  EXPECT_FALSE(r.ok(1e-6));
  EXPECT_EQ(r.wrong, 1);
}
