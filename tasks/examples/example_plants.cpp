#include "tasks/examples/example_plants.hpp"

#include <cmath>

#include "engine/ocp/kernel_plant.hpp"

namespace dynopt::tasks {

namespace {
VariableInfo var(const std::string& name, const std::string& unit, double lo, double hi,
                 double scale = 1.0) {
  VariableInfo v;
  v.name = name;
  v.unit = unit;
  v.bounds = {lo, hi};
  v.scale = scale;
  return v;
}

struct DoubleIntegratorKernel {
  template <class T>
  void operator()(const T* w, T* xd) const {
    xd[0] = w[2];  // x' = v
    xd[1] = w[3];  // v' = u
  }
};

struct BrachistochroneKernel {
  double g;
  template <class T>
  void operator()(const T* w, T* xd) const {
    using std::cos;
    using std::sin;
    const T& v = w[3];
    const T& th = w[4];
    xd[0] = v * sin(th);
    xd[1] = v * cos(th);
    xd[2] = g * cos(th);
  }
};

struct GoddardKernel {
  GoddardParams p;
  template <class T>
  void operator()(const T* w, T* xd) const {
    using std::exp;
    const T& h = w[1];
    const T& v = w[2];
    const T& m = w[3];
    const T& thrust = w[4];
    const T drag = p.drag_coefficient * v * v * exp(-p.drag_scale_height * (h - 1.0));
    xd[0] = v;
    xd[1] = (thrust - drag) / m - 1.0 / (h * h);
    xd[2] = -thrust / p.exhaust_velocity;
  }
};
}  // namespace

PlantPtr makeDoubleIntegrator(double control_bound) {
  return std::make_shared<KernelPlant<DoubleIntegratorKernel>>(
      DoubleIntegratorKernel{},
      std::vector<VariableInfo>{var("x", "m", -10, 10), var("v", "m/s", -10, 10)},
      std::vector<VariableInfo>{var("u", "m/s^2", -control_bound, control_bound)},
      std::vector<VariableInfo>{}, "double integrator x'' = u");
}

PlantPtr makeBrachistochrone(double gravity) {
  return std::make_shared<KernelPlant<BrachistochroneKernel>>(
      BrachistochroneKernel{gravity},
      std::vector<VariableInfo>{var("x", "m", -10, 10), var("y", "m", -10, 10),
                                var("v", "m/s", 0, 20)},
      std::vector<VariableInfo>{var("theta", "rad", -0.5 * M_PI, M_PI)}, std::vector<VariableInfo>{},
      "brachistochrone (y downward), g = " + std::to_string(gravity) + " m/s^2");
}

PlantPtr makeGoddard(const GoddardParams& p) {
  return std::make_shared<KernelPlant<GoddardKernel>>(
      GoddardKernel{p},
      std::vector<VariableInfo>{var("h", "-", 1.0, 2.0), var("v", "-", 0.0, 1.0),
                                var("m", "-", 0.5, 1.0)},
      std::vector<VariableInfo>{var("T", "-", 0.0, p.max_thrust)}, std::vector<VariableInfo>{},
      "Goddard rocket (COPS 3.0, dimensionless)");
}

}  // namespace dynopt::tasks
