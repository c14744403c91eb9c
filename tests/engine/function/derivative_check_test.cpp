// The finite-difference oracle (engine/function/derivative_check.hpp) flags wrong and
// undeclared derivatives.
#include "engine/function/derivative_check.hpp"

#include <gtest/gtest.h>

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
