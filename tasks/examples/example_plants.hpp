#pragma once
/// \file example_plants.hpp
/// Small plants with known optimal-control answers, used by `configs/examples/` and the tests.
#include "engine/ocp/plant.hpp"

namespace dynopt::tasks {

/// x' = v, v' = u. States x (m), v (m/s); control u (m/s^2).
PlantPtr makeDoubleIntegrator(double control_bound = 50.0);

/// Brachistochrone, y measured downward: x' = v sin(theta), y' = v cos(theta),
/// v' = g cos(theta). States x, y (m), v (m/s); control theta (rad, from the vertical).
PlantPtr makeBrachistochrone(double gravity = 9.80665);

/// Goddard rocket in the dimensionless form of the COPS 3.0 benchmark (Dolan, Moré & Munson
/// 2004, problem "goddard"): h' = v, v' = (T - D(h, v))/m - 1/h^2, m' = -T/c, with drag
/// D = Dc v^2 exp(-hc (h - 1)), Dc = 0.5 vc m0 / g0 = 310, hc = 500, c = 0.5 sqrt(g0 h0) = 0.5,
/// thrust 0 <= T <= Tmax = 3.5. States h, v, m; control T.
struct GoddardParams {
  double drag_coefficient = 310.0;
  double drag_scale_height = 500.0;
  double exhaust_velocity = 0.5;
  double max_thrust = 3.5;
};
PlantPtr makeGoddard(const GoddardParams& p = {});

}  // namespace dynopt::tasks
