#pragma once
/// \file derivative_check.hpp
/// Finite-difference oracles for point functions and assembled NLPs, decisive about which side
/// is wrong.
///
/// Error of an entry: e = |a - f| / max(1, |a|, |f|) (absolute for entries below 1, relative
/// above), a the analytic value and f the finite-difference estimate; an entry passes when
/// e <= tol.
///
/// Two passes per input column j:
///  1. central difference D(h) = (y(w + h e_j) - y(w - h e_j)) / 2h with h = step * max(1,|w_j|)
///     for every column (cheap: two evaluations);
///  2. the columns with an entry whose pass-1 error exceeds sweep_above * tol (1e-8 by default;
///     or an undeclared entry above it) are re-checked by a step sweep: for s in {1e-3, 1e-4,
///     ..., 1e-8} (times max(1, |w_j|)) the Richardson-extrapolated central difference
///     R(s) = (4 D(s/2) - D(s)) / 3 (truncation error O(s^4) instead of O(s^2)); the step is
///     chosen where R is most stable, u(s_k) = max(|R(s_k) - R(s_{k-1})|, |R(s_k) - R(s_{k+1})|)
///     smallest, without looking at the analytic value, and u is reported as the estimate's
///     uncertainty. Sharp smooth switches (tanh of width 1e-3 m/s in a metabolic model) give
///     plain central differences at h = 1e-6 truncation errors of ~1e-4; the sweep resolves
///     them to ~1e-10.
/// After pass 2 an entry that still fails is *wrong* (the analytic value disagrees with an FD
/// estimate whose uncertainty is below tol) or *unresolved* (the FD uncertainty itself exceeds
/// tol: the check cannot decide; counted separately, still not ok).
#include <string>
#include <vector>

#include "engine/function/nlp.hpp"
#include "engine/function/point_function.hpp"

namespace dynopt {

struct DerivativeReport {
  double max_error = 0.0;  ///< largest error e (after the step sweep)
  std::string worst;       ///< where it occurred, with both values, step and FD uncertainty
  int checked = 0;         ///< entries compared
  /// Structurally missing entries: FD non-zero (beyond tolerance) where no slot was declared.
  int missing = 0;
  int refined = 0;     ///< entries re-checked by the Richardson step sweep (pass 2)
  int wrong = 0;       ///< failing entries with an FD uncertainty below tol (analytic wrong)
  int unresolved = 0;  ///< failing entries whose FD uncertainty exceeds tol (cannot decide)
  /// The entries with the largest pass-1 (central-difference) errors that pass 2 re-checked,
  /// largest first (at most 3): how far the plain central difference was off and what the
  /// sweep found, so a user can see which side was wrong.
  std::vector<std::pair<double, std::string>> largest_central_errors;
  int columns = 0;     ///< input columns checked (all, unless sampled)
  int total_columns = 0;
  bool ok(double tol) const { return max_error <= tol && missing == 0; }
  /// "ok", "analytic derivative disagrees with FD" or "FD cannot resolve" (for messages).
  std::string verdict(double tol) const;
};

struct DerivativeCheckOptions {
  double step = 1e-6;  ///< pass-1 relative step
  double tol = 1e-6;
  bool sweep = true;   ///< pass 2 (Richardson step sweep) on failing columns
  /// Pass-1 error (or undeclared |FD|) above which a column goes to pass 2, as a fraction of
  /// tol: below 1 so that the errors reported near tol are the sweep's, not central-difference
  /// noise that happens to pass.
  double sweep_above = 0.01;
  /// Check only every column_stride-th input column (1 = all); the columns are j = offset,
  /// offset + stride, ... so that repeated calls with offsets 0..stride-1 cover all of them.
  int column_stride = 1;
  int column_offset = 0;
};

/// Checks a point function's Jacobian (and Hessian of lambda^T y when it has one) at w.
DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w,
                                    double step = 1e-6, double tol = 1e-6);
DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w,
                                    const DerivativeCheckOptions& opt);

/// Checks the NLP's objective gradient and constraint Jacobian (and the Lagrangian Hessian when
/// available, against differences of the gradients) at z.
DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z, double step = 1e-6,
                          double tol = 1e-6);
DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z,
                          const DerivativeCheckOptions& opt);

}  // namespace dynopt
