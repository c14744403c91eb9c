#pragma once
/// \file point_checks.hpp
/// Random evaluation points and the finite-difference check of a point function
/// (engine/function/derivative_check.hpp) as a test expectation.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/function/derivative_check.hpp"

namespace dynopt::testing {

/// n values uniform in [lo, hi] (reproducible from `seed`).
inline std::vector<double> randomPoint(int n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  std::vector<double> w(n);
  for (auto& v : w) v = U(rng);
  return w;
}

/// Expects f's Jacobian (and Hessian when it has one) to match central differences at w.
inline void expectDerivativesOk(const PointFunction& f, const std::vector<double>& w) {
  const auto r = checkPointFunction(f, w);
  EXPECT_TRUE(r.ok(1e-6)) << f.name() << ": " << r.max_error << " at " << r.worst << ", missing "
                          << r.missing;
  EXPECT_GT(r.checked, 0);
}

}  // namespace dynopt::testing
