#pragma once
/// \file trajectory.hpp
/// `Trajectory`: named states, controls and parameters on a time grid (SI units).
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace dynopt {

struct Trajectory {
  std::vector<double> time;  ///< s, strictly increasing
  std::vector<std::string> state_names, control_names, parameter_names;
  Eigen::MatrixXd states;    ///< time.size() x nx
  Eigen::MatrixXd controls;  ///< time.size() x nu
  Eigen::VectorXd parameters;

  int size() const { return static_cast<int>(time.size()); }
  /// Linear interpolation in time (clamped at the ends) of a column of `states` / `controls`.
  static double interpolate(const std::vector<double>& t, const Eigen::MatrixXd& m, int col,
                            double at);
  double stateAt(int i, double at) const { return interpolate(time, states, i, at); }
  double controlAt(int j, double at) const { return interpolate(time, controls, j, at); }
};

}  // namespace dynopt
