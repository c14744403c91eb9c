// AffineNlp (engine/transcription/affine_nlp.hpp): a small NLP assembled by hand, with every
// kind of aggregate (linear parts, point-function terms with affine weights, constraint rows,
// a ratio objective N / D), checked against values worked out by hand and against finite
// differences (gradient, Jacobian, Lagrangian Hessian); and the NLPs that direct collocation
// assembles on the known-answer problems.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/function/autodiff_function.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/transcription/affine_nlp.hpp"
#include "engine/transcription/collocation.hpp"
#include "tests/support/example_problems.hpp"

using namespace dynopt;

namespace {
using known::brachistochrone;
using known::brysonDenham;
using known::doubleIntegrator;
using known::goddard;

/// y = [w0^2 w1, sin(w1) + w0 w2] (non-zero second derivatives in every pair but (w2, w2)).
struct Kernel {
  int numInputs() const { return 3; }
  int numOutputs() const { return 2; }
  template <class T>
  void operator()(const T* w, T* y) const {
    using std::sin;
    y[0] = w[0] * w[0] * w[1];
    y[1] = sin(w[1]) + w[0] * w[2];
  }
};

/// Variables a, b, c (scaled: physical = scale z + offset); f evaluated at w = (a, b + 1, 2c);
/// the constraint row Q1 = a - 3 + (0.5 + c) f0(w) (a term with an affine weight) and the
/// objective 2 N / D with N = b + f1(w) and the linear aggregate D = 1 + c + a / 4 (two
/// columns, so the ratio's Hessian has off-diagonal and diagonal terms).
struct HandNlp {
  AffineNlp nlp;
  int a, b, c, q1, num, den;
  HandNlp() {
    a = nlp.addVariable("a", -2.0, 2.0, 0.3, 2.0, 0.1);
    b = nlp.addVariable("b", -2.0, 2.0, -0.4, 0.5, -0.2);
    c = nlp.addVariable("c", 0.0, 3.0, 0.7);
    const int e = nlp.addEval(makeAutoDiff(Kernel{}, "f"),
                              {nlp.var(a), nlp.var(b) + Affine::constant(1.0), 2.0 * nlp.var(c)});
    q1 = nlp.addAggregate();
    nlp.addLinear(q1, nlp.var(a) + Affine::constant(-3.0));
    nlp.addTerm(q1, e, 0, Affine::constant(0.5) + nlp.var(c));
    nlp.addConstraintRow(q1, "q1", -1.0, 1.0);
    num = nlp.addAggregate();
    nlp.addLinear(num, nlp.var(b));
    nlp.addTerm(num, e, 1, Affine::constant(1.0));
    den = nlp.addAggregate();
    nlp.addLinear(den, Affine::constant(1.0) + nlp.var(c) + 0.25 * nlp.var(a));
    nlp.addObjective("ratio", 2.0, num, den);
    nlp.finalize();
  }
};

}  // namespace

TEST(AffineNlp, ValuesMatchTheHandWrittenProblem) {
  HandNlp h;
  ASSERT_EQ(h.nlp.numVariables(), 3);
  ASSERT_EQ(h.nlp.numConstraints(), 1);
  const std::vector<double> z = {0.2, -0.6, 0.9};
  const double A = 2.0 * 0.2 + 0.1, B = 0.5 * -0.6 - 0.2, C = 0.9;  // physical values
  const double w0 = A, w1 = B + 1.0, w2 = 2.0 * C;
  const double f0 = w0 * w0 * w1, f1 = std::sin(w1) + w0 * w2;
  double g = 0.0;
  h.nlp.constraints(z.data(), &g);
  EXPECT_NEAR(g, A - 3.0 + (0.5 + C) * f0, 1e-14);
  EXPECT_NEAR(h.nlp.objective(z.data()), 2.0 * (B + f1) / (1.0 + C + 0.25 * A), 1e-14);
  EXPECT_NEAR(h.nlp.physical(z.data(), h.a), A, 1e-15);
  EXPECT_NEAR(h.nlp.scaledFromPhysical(h.b, B), -0.6, 1e-15);
  // bounds are handed to the solver in the scaled variables
  std::vector<double> zl(3), zu(3), gl(1), gu(1);
  h.nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  EXPECT_NEAR(zl[h.a], (-2.0 - 0.1) / 2.0, 1e-15);
  EXPECT_NEAR(zu[h.b], (2.0 + 0.2) / 0.5, 1e-15);
  EXPECT_EQ(gl[0], -1.0);
  EXPECT_EQ(gu[0], 1.0);
}

TEST(AffineNlp, DerivativesOfTheHandWrittenProblemMatchFiniteDifferences) {
  HandNlp h;
  ASSERT_TRUE(h.nlp.hasHessian());
  for (const std::vector<double>& z :
       {std::vector<double>{0.2, -0.6, 0.9}, std::vector<double>{-0.4, 1.1, 2.3}}) {
    const auto r = checkNlp(h.nlp, z);
    EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    EXPECT_GT(r.checked, 6);
  }
}

TEST(Derivatives, AssembledNlpMatchesFiniteDifferences) {
  for (const Problem& p : {doubleIntegrator(), brachistochrone()})
    for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson}) {
      DirectCollocation dc(p, {s, 6});
      std::vector<double> z(dc.nlp().numVariables());
      dc.nlp().startPoint(z.data());
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> U(-0.3, 0.3);
      for (auto& v : z) v += U(rng);
      const auto r = checkNlp(dc.nlp(), z);
      EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    }
}

TEST(Derivatives, GoddardAndPathConstraintNlp) {
  for (const Problem& p : {goddard(), brysonDenham()})
    for (auto s : {CollocationScheme::Trapezoidal, CollocationScheme::HermiteSimpson}) {
      DirectCollocation dc(p, {s, 5});
      std::vector<double> z(dc.nlp().numVariables());
      dc.nlp().startPoint(z.data());
      // small perturbations: Goddard's drag grows like exp(-500 (h - 1))
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> U(-0.003, 0.003);
      for (auto& v : z) v += U(rng);
      const auto r = checkNlp(dc.nlp(), z);
      EXPECT_TRUE(r.ok(1e-6)) << r.max_error << " at " << r.worst << " missing " << r.missing;
    }
}

