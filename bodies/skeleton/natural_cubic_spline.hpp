#pragma once
/// \file natural_cubic_spline.hpp
/// Natural cubic interpolating spline y = s(x) of one variable, evaluable for any dynopt scalar.
#include <algorithm>
#include <vector>

#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Natural cubic spline through knots (x_i, y_i), i = 0..n, with s''(x_0) = s''(x_n) = 0.
///
/// On [x_i, x_{i+1}] with t = x - x_i:
/// \f$ s(x) = y_i + b_i t + c_i t^2 + d_i t^3 \f$.
/// Outside [x_0, x_n] the spline is extended linearly with the end slope, which keeps it C2
/// because the natural end conditions make s'' vanish there. Two knots give a straight line.
/// Units are those of the data (for a knee translation: x in rad, y in m).
class NaturalCubicSpline {
 public:
  NaturalCubicSpline() = default;
  /// \param x knot abscissae, strictly increasing, at least 2
  /// \param y knot values, same size as x
  /// \throws InputError on bad sizes or non-increasing x
  NaturalCubicSpline(std::vector<double> x, std::vector<double> y);

  /// Number of knots.
  int numKnots() const { return static_cast<int>(x_.size()); }
  const std::vector<double>& knotsX() const { return x_; }
  const std::vector<double>& knotsY() const { return y_; }

  /// s(x), s'(x), s''(x). The interval is chosen from the plain value of x, the polynomial is
  /// evaluated in T, so AD derivatives are exact inside an interval.
  template <class T>
  void evaluate(const T& x, T& f, T& df, T& ddf) const {
    const double xv = value(x);
    const int n = static_cast<int>(x_.size()) - 1;
    if (xv <= x_[0]) {
      const T t = x - x_[0];
      f = y_[0] + b_[0] * t;
      df = T(b_[0]);
      ddf = T(0.0);
      return;
    }
    if (xv >= x_[n]) {
      const T t = x - x_[n];
      f = y_[n] + end_slope_ * t;
      df = T(end_slope_);
      ddf = T(0.0);
      return;
    }
    const int i = static_cast<int>(std::upper_bound(x_.begin(), x_.end(), xv) - x_.begin()) - 1;
    const T t = x - x_[i];
    f = y_[i] + t * (b_[i] + t * (c_[i] + t * d_[i]));
    df = b_[i] + t * (2.0 * c_[i] + t * (3.0 * d_[i]));
    ddf = 2.0 * c_[i] + t * (6.0 * d_[i]);
  }

  /// Convenience: s(x) in double.
  double operator()(double x) const {
    double f, df, ddf;
    evaluate(x, f, df, ddf);
    return f;
  }

 private:
  std::vector<double> x_, y_, b_, c_, d_;
  double end_slope_ = 0.0;
};

}  // namespace dynopt::bodies
