// Every point function the engine and the example plants provide, against central differences.
#include <gtest/gtest.h>

#include <random>

#include "engine/function/derivative_check.hpp"
#include "engine/ocp/functions.hpp"
#include "engine/core/names.hpp"
#include "tasks/examples/example_plants.hpp"

using namespace dynopt;

namespace {
std::vector<double> randomPoint(int n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  std::vector<double> w(n);
  for (auto& v : w) v = U(rng);
  return w;
}
void expectOk(const PointFunction& f, const std::vector<double>& w) {
  const auto r = checkPointFunction(f, w);
  EXPECT_TRUE(r.ok(1e-6)) << f.name() << ": " << r.max_error << " at " << r.worst << ", missing "
                          << r.missing;
  EXPECT_GT(r.checked, 0);
}
}  // namespace

TEST(PointFunctions, ExamplePlantDynamics) {
  for (const auto& plant : {tasks::makeDoubleIntegrator(), tasks::makeBrachistochrone(),
                            tasks::makeGoddard()}) {
    const auto f = plant->dynamics();
    for (unsigned seed : {1u, 2u, 3u}) {
      auto w = randomPoint(f->numInputs(), 0.2, 1.0, seed);
      w[1] = 1.0 + 0.005 * w[1];  // Goddard altitude near 1 (drag ~ exp(-500 (h - 1)))
      expectOk(*f, w);
    }
  }
}

TEST(PointFunctions, GenericFunctions) {
  const int n = 6;
  const auto w = randomPoint(n, -1.0, 1.0, 9);
  expectOk(*makeLinearFunction(n, {{1.0, {{0, 2.0}, {3, -1.0}}}, {0.0, {{5, 1.0}}}}, "lin"), w);
  expectOk(*makePowerSum(n, {{1, 1.0, 0.2}, {2, 3.0, 0.0}}, 2.0, 0.0, "sq"), w);
  expectOk(*makePowerSum(n, {{1, 1.0, 0.2}, {4, 0.5, 0.0}}, 3.0, 1e-2, "cube"), w);
  auto plant = tasks::makeBrachistochrone();
  const auto el = plant->endpointLayout();
  const auto we = randomPoint(el.size(), 0.2, 1.0, 4);
  expectOk(*atEndpoint(plant->dynamics(), el, EndpointSide::Final), we);
  expectOk(*atEndpoint(plant->dynamics(), el, EndpointSide::Initial), we);
  expectOk(*selectOutputs(plant->dynamics(), {2, 0}, {2.0, -1.0}),
           randomPoint(plant->pointLayout().size(), 0.2, 1.0, 5));
}

TEST(PointFunctions, CheckerDetectsWrongDerivatives) {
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

TEST(Names, GlobAndSuggestions) {
  EXPECT_TRUE(globMatch("q/*", "q/hip_flexion_r"));
  EXPECT_TRUE(globMatch("*_r", "q/hip_flexion_r"));
  EXPECT_TRUE(globMatch("a?c", "abc"));
  EXPECT_FALSE(globMatch("q/*", "v/hip"));
  EXPECT_EQ(closestName("hip_flexon_r", {"hip_flexion_r", "knee_angle_r"}), "hip_flexion_r");
  EXPECT_EQ(closestName("zzzzzz", {"x", "v"}), "");
}
