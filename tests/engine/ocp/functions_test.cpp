// The generic point functions costs and constraints are built from (engine/ocp/functions.hpp):
// affine rows, sums of powers, endpoint adapters and output selections, against central
// differences.
#include "engine/ocp/functions.hpp"

#include <gtest/gtest.h>

#include "tasks/examples/example_plants.hpp"
#include "tests/support/point_checks.hpp"

using namespace dynopt;
using dynopt::testing::expectDerivativesOk;
using dynopt::testing::randomPoint;

TEST(OcpFunctions, DerivativesMatchFiniteDifferences) {
  const int n = 6;
  const auto w = randomPoint(n, -1.0, 1.0, 9);
  expectDerivativesOk(*makeLinearFunction(n, {{1.0, {{0, 2.0}, {3, -1.0}}}, {0.0, {{5, 1.0}}}},
                                          "lin"),
                      w);
  expectDerivativesOk(*makePowerSum(n, {{1, 1.0, 0.2}, {2, 3.0, 0.0}}, 2.0, 0.0, "sq"), w);
  expectDerivativesOk(*makePowerSum(n, {{1, 1.0, 0.2}, {4, 0.5, 0.0}}, 3.0, 1e-2, "cube"), w);
  auto plant = tasks::makeBrachistochrone();
  const auto el = plant->endpointLayout();
  const auto we = randomPoint(el.size(), 0.2, 1.0, 4);
  expectDerivativesOk(*atEndpoint(plant->dynamics(), el, EndpointSide::Final), we);
  expectDerivativesOk(*atEndpoint(plant->dynamics(), el, EndpointSide::Initial), we);
  expectDerivativesOk(*selectOutputs(plant->dynamics(), {2, 0}, {2.0, -1.0}),
                      randomPoint(plant->pointLayout().size(), 0.2, 1.0, 5));
}
