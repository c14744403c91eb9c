// FiniteDifferenceHessian against exact Hessians (example plants) and its grouping.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "engine/function/fd_hessian.hpp"
#include "engine/ocp/functions.hpp"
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

/// Lower-triangle Hessian of lambda^T f as a map (row, col) -> value.
std::map<std::pair<int, int>, double> hessianMap(const PointFunction& f,
                                                 const std::vector<double>& w,
                                                 const std::vector<double>& lambda) {
  auto ws = f.createWorkspace();
  std::vector<double> h(f.hessianSparsity().size());
  f.evalHessian(ws.get(), w.data(), lambda.data(), h.data());
  std::map<std::pair<int, int>, double> m;
  for (size_t e = 0; e < h.size(); ++e) m[f.hessianSparsity()[e]] += h[e];
  return m;
}

}  // namespace

TEST(FiniteDifferenceHessian, MatchesExactHessiansOfTheExamplePlants) {
  for (const auto& plant : {tasks::makeDoubleIntegrator(), tasks::makeBrachistochrone(),
                            tasks::makeGoddard()}) {
    const auto f = plant->dynamics();
    ASSERT_TRUE(f->hasHessian());
    const FiniteDifferenceHessian fd(f);
    for (unsigned seed : {1u, 2u}) {
      auto w = randomPoint(f->numInputs(), 0.2, 1.0, seed);
      w[1] = 1.0 + 0.005 * w[1];  // Goddard altitude near 1
      const auto lambda = randomPoint(f->numOutputs(), -1.0, 1.0, seed + 10);
      const auto exact = hessianMap(*f, w, lambda);
      const auto approx = hessianMap(fd, w, lambda);
      // the FD pattern (inputs sharing an output) contains the exact one
      for (const auto& [rc, v] : exact) {
        ASSERT_TRUE(approx.count(rc)) << f->name() << " misses (" << rc.first << ", "
                                      << rc.second << ")";
        // forward differences: truncation error about h f'''/f'' relative; with h = 1e-7 and
        // Goddard's drag exp(-500 (h - 1)) (f'''/f'' ~ 500) about 5e-5; a wrong entry is
        // off by O(1)
        EXPECT_NEAR(approx.at(rc), v, 2e-4 * std::max(1.0, std::abs(v)))
            << f->name() << " (" << rc.first << ", " << rc.second << ")";
      }
      for (const auto& [rc, v] : approx) {
        if (!exact.count(rc)) {
          EXPECT_NEAR(v, 0.0, 1e-5) << f->name();
        }
      }
    }
  }
}

TEST(FiniteDifferenceHessian, GroupsInputsThatShareNoOutput) {
  // y0 = x0^2 x1, y1 = x2^3, y2 = sin(x3) x4: x2 may be perturbed with x0 or x3 (no common
  // output), but x0 and x1 (and x3 and x4) not together
  struct Toy final : PointFunction {
    Toy() : PointFunction("toy", 5, 3) {
      setJacobianSparsity({{0, 0}, {0, 1}, {1, 2}, {2, 3}, {2, 4}});
    }
    void doEval(FunctionWorkspace*, const double* w, double* y) const override {
      y[0] = w[0] * w[0] * w[1];
      y[1] = w[2] * w[2] * w[2];
      y[2] = std::sin(w[3]) * w[4];
    }
    void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                        double* jac) const override {
      doEval(ws, w, y);
      jac[0] = 2.0 * w[0] * w[1];
      jac[1] = w[0] * w[0];
      jac[2] = 3.0 * w[2] * w[2];
      jac[3] = std::cos(w[3]) * w[4];
      jac[4] = std::sin(w[3]);
    }
  };
  const auto toy = std::make_shared<Toy>();
  const FiniteDifferenceHessian fd(toy);
  EXPECT_EQ(fd.numGroups(), 2);
  const std::vector<double> w = {0.3, -0.7, 1.1, 0.4, 2.0}, lambda = {1.5, -0.5, 2.0};
  const auto h = hessianMap(fd, w, lambda);
  EXPECT_NEAR((h.at({0, 0})), 1.5 * 2.0 * w[1], 1e-6);
  EXPECT_NEAR((h.at({1, 0})), 1.5 * 2.0 * w[0], 1e-6);
  EXPECT_NEAR((h.at({1, 1})), 0.0, 1e-6);
  EXPECT_NEAR((h.at({2, 2})), -0.5 * 6.0 * w[2], 1e-6);
  EXPECT_NEAR((h.at({3, 3})), -2.0 * std::sin(w[3]) * w[4], 1e-6);
  EXPECT_NEAR((h.at({4, 3})), 2.0 * std::cos(w[3]), 1e-6);
  EXPECT_EQ(h.count({2, 0}), 0u);  // no output shares x0 and x2
  EXPECT_EQ(withHessian(toy)->hasHessian(), true);
  const auto exact = tasks::makeDoubleIntegrator()->dynamics();
  EXPECT_EQ(withHessian(exact), exact);  // functions with a Hessian are not wrapped
}
