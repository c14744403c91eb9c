#pragma once
/// \file register_examples.hpp
/// `registerExamples`: registers the example plants (`double_integrator`, `brachistochrone`,
/// `goddard`) with their configs. Called from `registerAll` and from the engine tests.
#include "engine/config/config_io.hpp"
#include "tasks/examples/example_plants.hpp"

namespace dynopt {
class RegistrySet;
}

namespace dynopt::tasks {

/// `plant: { type: double_integrator }`.
struct DoubleIntegratorConfig {
  double control_bound = 50.0;
  template <class V>
  void visit(V& v) {
    v("control_bound", control_bound, "m/s^2", "bounds the control: -bound <= u <= bound",
      {.min = 0.0, .min_exclusive = true});
  }
  bool operator==(const DoubleIntegratorConfig&) const = default;
};

/// `plant: { type: brachistochrone }`.
struct BrachistochroneConfig {
  double gravity = 9.80665;
  template <class V>
  void visit(V& v) {
    v("gravity", gravity, "m/s^2", "gravitational acceleration g (y points down)",
      {.min = 0.0, .min_exclusive = true});
  }
  bool operator==(const BrachistochroneConfig&) const = default;
};

/// `plant: { type: goddard }` (COPS 3.0 dimensionless parameters).
struct GoddardConfig {
  GoddardParams params;
  template <class V>
  void visit(V& v) {
    v("drag_coefficient", params.drag_coefficient, "-", "Dc = 0.5 vc m0 / g0 (COPS: 310)",
      {.min = 0.0});
    v("drag_scale_height", params.drag_scale_height, "-", "hc in exp(-hc (h - 1)) (COPS: 500)",
      {.min = 0.0});
    v("exhaust_velocity", params.exhaust_velocity, "-", "c = 0.5 sqrt(g0 h0) (COPS: 0.5)",
      {.min = 0.0, .min_exclusive = true});
    v("max_thrust", params.max_thrust, "-", "Tmax: 0 <= T <= Tmax (COPS: 3.5)",
      {.min = 0.0, .min_exclusive = true});
  }
  bool operator==(const GoddardConfig& o) const {
    return params.drag_coefficient == o.params.drag_coefficient &&
           params.drag_scale_height == o.params.drag_scale_height &&
           params.exhaust_velocity == o.params.exhaust_velocity &&
           params.max_thrust == o.params.max_thrust;
  }
};

/// The example plants with named outputs for costs and constraints:
/// double integrator `kinetic_energy` = v^2/2 (J/kg) and `power` = u v (W/kg); Goddard `drag`
/// D = Dc v^2 exp(-hc (h - 1)) (dimensionless).
PlantPtr makeDoubleIntegratorWithOutputs(const DoubleIntegratorConfig& c);
PlantPtr makeGoddardWithOutputs(const GoddardConfig& c);

void registerExamples(RegistrySet& reg);

}  // namespace dynopt::tasks
