#pragma once
/// \file smooth_math.hpp
/// Small C-infinity helpers shared by the muscle, metabolic and contact kernels.
///
/// All functions are templated on the scalar `T` (double, `Dual`, `Dual2`) and call maths
/// functions unqualified so that argument-dependent lookup finds the Eigen AutoDiff overloads.
/// Where a branch is taken it depends only on the *value* of the argument and both sides are the
/// same analytic function (written in two numerically stable forms), so derivatives of every
/// order are exact on both sides of the branch.
#include <cmath>

#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Inverse hyperbolic sine \f$\operatorname{asinh}(x) = \ln(x + \sqrt{x^2 + 1})\f$, evaluated
/// through the odd symmetry for negative x to avoid cancellation (Eigen AutoDiff has no asinh).
template <class T>
T smoothAsinh(const T& x) {
  using std::log;
  using std::sqrt;
  if (value(x) >= 0.0) return T(log(x + sqrt(x * x + 1.0)));
  const T y = -x;
  return T(-log(y + sqrt(y * y + 1.0)));
}

/// Softplus ramp \f$r_w(x) = w \ln(1 + e^{x/w})\f$: a smooth \f$\max(x, 0)\f$ of width w (same
/// units as x). \f$r_w(x) - \max(x,0) \in (0, w\ln 2]\f$, largest at x = 0, and below
/// \f$w e^{-|x|/w}\f$ for |x| > 0.
template <class T>
T softplus(const T& x, double w) {
  using std::exp;
  using std::log;
  const T z = x / w;
  if (value(z) > 0.0) return T(x + w * log(1.0 + exp(-z)));
  return T(w * log(1.0 + exp(z)));
}

/// Smooth unit step \f$H_w(x) = \tfrac12\left(1 + \tanh(x/w)\right)\f$ of width w (units of x):
/// \f$H_w(\pm 3w) = 0.9975 / 0.0025\f$.
template <class T>
T smoothStep(const T& x, double w) {
  using std::tanh;
  return T(0.5 + 0.5 * tanh(x / w));
}

/// Smooth blend `lo` for x < 0 and `hi` for x > 0: \f$lo + (hi - lo) H_w(x)\f$.
template <class T>
T smoothSwitch(const T& x, const T& lo, const T& hi, double w) {
  return T(lo + (hi - lo) * smoothStep(x, w));
}

/// Piecewise-linear function through knots (x_i, y_i), constant outside, made smooth by
/// replacing each slope change with a softplus ramp of width w:
/// \f$f(x) = y_0 + \sum_i (s_i - s_{i-1})\, r_w(x - x_i)\f$ (s_{-1} = 0, s_{n-1} = 0).
/// Away from the knots (|x - x_i| >> w) it equals the piecewise-linear function to
/// \f$|{\Delta s}|\, w\, e^{-|x-x_i|/w}\f$.
template <class T, int N>
T smoothPiecewiseLinear(const T& x, const double (&xs)[N], const double (&ys)[N], double w) {
  T f = T(ys[0]);
  double previous_slope = 0.0;
  for (int i = 0; i < N; ++i) {
    const double slope = (i + 1 < N) ? (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) : 0.0;
    const double change = slope - previous_slope;
    if (change != 0.0) f += change * softplus(T(x - xs[i]), w);
    previous_slope = slope;
  }
  return f;
}

/// Plain (kinked) piecewise-linear interpolation with constant extrapolation; reference for
/// smoothPiecewiseLinear (double only).
template <int N>
double piecewiseLinear(double x, const double (&xs)[N], const double (&ys)[N]) {
  if (x <= xs[0]) return ys[0];
  for (int i = 0; i + 1 < N; ++i)
    if (x <= xs[i + 1]) return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i]);
  return ys[N - 1];
}

}  // namespace dynopt::bodies
