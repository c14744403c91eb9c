#include "engine/io/trajectory.hpp"

#include <algorithm>

namespace dynopt {

double Trajectory::interpolate(const std::vector<double>& t, const Eigen::MatrixXd& m, int col,
                               double at) {
  if (t.empty()) return 0.0;
  if (at <= t.front()) return m(0, col);
  if (at >= t.back()) return m(static_cast<int>(t.size()) - 1, col);
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  const int k = static_cast<int>(it - t.begin());
  const double a = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return (1.0 - a) * m(k - 1, col) + a * m(k, col);
}

}  // namespace dynopt
