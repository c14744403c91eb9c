#pragma once
/// \file derivative_check.hpp
/// Central finite-difference oracles for point functions and assembled NLPs.
///
/// Relative error of an entry: |a - f| / max(1, |f|) (absolute for small entries), where a is
/// the analytic value and f the central difference with step h * max(1, |x_j|).
#include <string>
#include <vector>

#include "engine/function/nlp.hpp"
#include "engine/function/point_function.hpp"

namespace dynopt {

struct DerivativeReport {
  double max_error = 0.0;  ///< largest relative error
  std::string worst;       ///< where it occurred
  int checked = 0;         ///< entries compared
  /// Structurally missing entries: FD non-zero (beyond tolerance) where no slot was declared.
  int missing = 0;
  bool ok(double tol) const { return max_error <= tol && missing == 0; }
};

/// Checks a point function's Jacobian (and Hessian of lambda^T y when it has one) at w.
DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w,
                                    double step = 1e-6, double tol = 1e-6);

/// Checks the NLP's objective gradient and constraint Jacobian (and the Lagrangian Hessian when
/// available, against differences of the gradients) at z.
DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z, double step = 1e-6,
                          double tol = 1e-6);

}  // namespace dynopt
