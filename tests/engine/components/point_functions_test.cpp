// Point-function combinators of the registered goals (engine/components/point_functions.hpp):
// exact first and second derivatives against finite differences.
#include "engine/components/point_functions.hpp"

#include <gtest/gtest.h>

#include <random>

#include "engine/function/derivative_check.hpp"
#include "engine/ocp/functions.hpp"
#include "tasks/examples/register_examples.hpp"

using namespace dynopt;

TEST(Combinators, StackAndSumOfSquaresDerivatives) {
  auto plant = tasks::makeGoddardWithOutputs({});
  const auto pl = plant->pointLayout();
  const auto lin = makeLinearFunction(
      pl.size(), {{0.5, {{pl.x(0), 2.0}, {pl.u(0), -1.0}}}, {0.0, {{pl.x(1), 1.0}}}}, "lin");
  const auto outs = plant->outputs({"drag"});
  const auto stack = makeStack({lin, outs}, "stack");
  const auto sos = makeSumOfSquares(stack, 0.7, "sos");
  ASSERT_EQ(stack->numOutputs(), 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> w = {U(rng), 1.0 + 0.01 * U(rng), U(rng), 0.6 + 0.4 * U(rng), 3.5 * U(rng)};
    for (const auto& f : {stack, sos}) {
      const DerivativeReport r = checkPointFunction(*f, w);
      EXPECT_TRUE(r.ok(1e-6)) << f->name() << ": " << r.max_error << " " << r.worst;
    }
  }
}

