#pragma once
// Double integrators side by side, for the tied-control tests: toys with several controls.
#include <memory>
#include <string>
#include <vector>

#include "engine/ocp/functions.hpp"
#include "engine/ocp/kernel_plant.hpp"
#include "engine/ocp/problem.hpp"

namespace dynopt::known {

/// n double integrators: x_i' = v_i, v_i' = u_i; w = [t, x_1, v_1, ..., x_n, v_n, u_1..u_n].
struct IntegratorsKernel {
  int n = 2;
  template <class T>
  void operator()(const T* w, T* xd) const {
    for (int i = 0; i < n; ++i) {
      xd[2 * i] = w[2 + 2 * i];
      xd[2 * i + 1] = w[1 + 2 * n + i];
    }
  }
};

/// One double integrator per name: states "x/NAME" (m) and "v/NAME" (m/s) in [-10, 10],
/// control "u/NAME" (m/s^2) in [-50, 50].
inline PlantPtr makeIntegrators(const std::vector<std::string>& names) {
  auto var = [](const std::string& name, const std::string& unit, double bound) {
    VariableInfo v;
    v.name = name;
    v.unit = unit;
    v.bounds = {-bound, bound};
    return v;
  };
  std::vector<VariableInfo> x, u;
  for (const auto& n : names) {
    x.push_back(var("x/" + n, "m", 10.0));
    x.push_back(var("v/" + n, "m/s", 10.0));
    u.push_back(var("u/" + n, "m/s^2", 50.0));
  }
  return std::make_shared<KernelPlant<IntegratorsKernel>>(
      IntegratorsKernel{static_cast<int>(names.size())}, x, u, std::vector<VariableInfo>{},
      "double integrators (test)");
}

/// Integrators a and b. a moves from rest at 0 to rest at 1 in 1 s; b starts at rest at 0 and
/// ends free; cost = integral of u_a^2 + u_b^2 dt. Untied, u_b = 0 and J* = 12; tied
/// (u_b = sign * u_a) b follows a (x_b = sign * x_a) and J* = 24, the answer of one integrator
/// with twice the cost. `ub` bounds u/b (m/s^2).
inline Problem twoIntegrators(bool tie, double sign = 1.0, Bounds ub = {-50.0, 50.0}) {
  auto plant = makeIntegrators({"a", "b"});
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x/*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v/*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x/a", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v/a", {0.0, 0.0}, BoundsPart::Final);
  b.setBounds("u/b", ub);
  if (tie) b.tieControls("u/a", "u/b", sign);
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.u(1), 1.0, 0.0}}, 2.0, 0.0,
                          "u_a^2 + u_b^2")});
  return b.build();
}

}  // namespace dynopt::known
