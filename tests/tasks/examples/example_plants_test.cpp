// The known-answer example plants (tasks/examples/): dynamics and named outputs against central
// differences.
#include "tasks/examples/example_plants.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tests/support/point_checks.hpp"

using namespace dynopt;
using dynopt::testing::expectDerivativesOk;
using dynopt::testing::randomPoint;

TEST(ExamplePlants, DynamicsDerivatives) {
  for (const auto& plant : {tasks::makeDoubleIntegrator(), tasks::makeBrachistochrone(),
                            tasks::makeGoddard()}) {
    const auto f = plant->dynamics();
    for (unsigned seed : {1u, 2u, 3u}) {
      auto w = randomPoint(f->numInputs(), 0.2, 1.0, seed);
      w[1] = 1.0 + 0.005 * w[1];  // Goddard altitude near 1 (drag ~ exp(-500 (h - 1)))
      expectDerivativesOk(*f, w);
    }
  }
}

TEST(ExamplePlants, OutputsAndTheirDerivatives) {
  const auto di = tasks::makeDoubleIntegratorWithOutputs({});
  EXPECT_EQ(di->outputNames(), (std::vector<std::string>{"kinetic_energy", "power"}));
  EXPECT_EQ(di->outputUnit("power"), "W/kg");
  const auto f = di->outputs({"power", "kinetic_energy"});
  // w = [t, x, v, u]: power u v, kinetic energy v^2 / 2
  const std::vector<double> w = {0.1, 0.3, -1.5, 2.0};
  std::vector<double> y(2);
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y.data());
  EXPECT_DOUBLE_EQ(y[0], -3.0);
  EXPECT_DOUBLE_EQ(y[1], 1.125);
  expectDerivativesOk(*f, w);
  EXPECT_THROW(di->outputs({"powr"}), InputError);
  const auto g = tasks::makeGoddardWithOutputs({});
  auto wg = randomPoint(g->pointLayout().size(), 0.2, 1.0, 7);
  wg[1] = 1.0 + 0.005 * wg[1];
  expectDerivativesOk(*g->outputs({"drag"}), wg);
}
