#include "bodies/skeleton/natural_cubic_spline.hpp"

#include <string>

#include "engine/core/error.hpp"

namespace dynopt::bodies {

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t m = x_.size();
  if (m < 2 || y_.size() != m)
    throw InputError("NaturalCubicSpline: need at least 2 knots and as many values as knots (got " +
                     std::to_string(m) + " x, " + std::to_string(y_.size()) + " y)");
  for (std::size_t i = 0; i + 1 < m; ++i)
    if (!(x_[i + 1] > x_[i]))
      throw InputError("NaturalCubicSpline: knots must be strictly increasing (index " +
                       std::to_string(i + 1) + ")");
  const std::size_t n = m - 1;  // number of intervals
  std::vector<double> h(n), sec(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) h[i] = x_[i + 1] - x_[i];
  // Tridiagonal system for the interior second derivatives (Thomas algorithm):
  // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (dy_i / h_i - dy_{i-1} / h_{i-1}).
  if (n >= 2) {
    const std::size_t k = n - 1;
    std::vector<double> diag(k), upper(k), rhs(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = j + 1;
      diag[j] = 2.0 * (h[i - 1] + h[i]);
      upper[j] = h[i];
      rhs[j] = 6.0 * ((y_[i + 1] - y_[i]) / h[i] - (y_[i] - y_[i - 1]) / h[i - 1]);
    }
    for (std::size_t j = 1; j < k; ++j) {
      const double w = h[j] / diag[j - 1];  // sub-diagonal entry of row j is h_{j}
      diag[j] -= w * upper[j - 1];
      rhs[j] -= w * rhs[j - 1];
    }
    sec[k] = rhs[k - 1] / diag[k - 1];
    for (std::size_t j = k - 1; j-- > 0;) sec[j + 1] = (rhs[j] - upper[j] * sec[j + 2]) / diag[j];
  }
  b_.resize(n);
  c_.resize(n);
  d_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    b_[i] = (y_[i + 1] - y_[i]) / h[i] - h[i] * (2.0 * sec[i] + sec[i + 1]) / 6.0;
    c_[i] = 0.5 * sec[i];
    d_[i] = (sec[i + 1] - sec[i]) / (6.0 * h[i]);
  }
  end_slope_ = b_[n - 1] + 0.5 * h[n - 1] * (sec[n - 1] + sec[n]);
}

}  // namespace dynopt::bodies
