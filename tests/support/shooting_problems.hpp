#pragma once
/// \file shooting_problems.hpp
/// Test plants and problems shared by the integrator and shooting tests and `bench_shooting`.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/ocp/functions.hpp"
#include "engine/ocp/kernel_plant.hpp"
#include "engine/ocp/problem.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "tasks/examples/example_plants.hpp"
#include "tests/support/example_problems.hpp"

namespace dynopt::shooting_test {

inline VariableInfo variable(const std::string& name, const std::string& unit, double lo,
                             double hi) {
  VariableInfo v;
  v.name = name;
  v.unit = unit;
  v.bounds = {lo, hi};
  return v;
}

/// Damped, driven pendulum with static parameters (exercises f_t and f_p):
/// th' = om, om' = -(g/l) sin th - c om + u + a sin(3 t), w = [t, th, om, u, c, a].
struct PendulumKernel {
  double g_over_l = 9.81;
  template <class T>
  void operator()(const T* w, T* xd) const {
    using std::sin;
    xd[0] = w[2];
    xd[1] = -g_over_l * sin(w[1]) - w[4] * w[2] + w[3] + w[5] * sin(3.0 * w[0]);
  }
};

inline PlantPtr makePendulum() {
  return std::make_shared<KernelPlant<PendulumKernel>>(
      PendulumKernel{},
      std::vector<VariableInfo>{variable("th", "rad", -4.0, 4.0),
                                variable("om", "rad/s", -20.0, 20.0)},
      std::vector<VariableInfo>{variable("u", "rad/s^2", -10.0, 10.0)},
      std::vector<VariableInfo>{variable("c", "1/s", 0.0, 2.0), variable("a", "rad/s^2", -1.0, 1.0)},
      "driven damped pendulum (test)");
}

/// Harmonic oscillator x' = v, v' = -x + u (analytic solution for u = 0).
struct OscillatorKernel {
  template <class T>
  void operator()(const T* w, T* xd) const {
    xd[0] = w[2];
    xd[1] = -w[1] + w[3];
  }
};

inline PlantPtr makeOscillator() {
  return std::make_shared<KernelPlant<OscillatorKernel>>(
      OscillatorKernel{},
      std::vector<VariableInfo>{variable("x", "m", -10, 10), variable("v", "m/s", -10, 10)},
      std::vector<VariableInfo>{variable("u", "m/s^2", -10, 10)}, std::vector<VariableInfo>{},
      "harmonic oscillator (test)");
}

/// Ipopt with the limited-memory Hessian (shooting has no exact one), tolerance 1e-9, exact
/// bounds, quiet: the settings of the shooting known-answer tests and `bench_shooting`.
inline IpoptOptions lbfgs() {
  IpoptOptions o;
  o.hessian = HessianMode::LimitedMemory;
  o.tolerance = 1e-9;
  o.bound_relax_factor = 0.0;
  o.progress = false;
  o.max_iterations = 1000;
  return o;
}

// The known-answer problems are shared with the collocation tests (tests/support).
using known::brachistochrone;
using known::doubleIntegrator;

/// Goddard rocket, COPS 3.0 (see known::goddard), with the guess: constant thrust 1 for 0.2,
/// which burns exactly the 0.4 of fuel (m' = -T/c, c = 0.5) while keeping T/m > 1 so the rocket
/// climbs from the start.
inline Problem goddard() {
  Problem p = known::goddard();
  p.controls[0].guess = 1.0;
  return p;
}

/// A pendulum problem that touches every code path: free final time, free parameters, a path
/// constraint (on om and on u + th), point constraints, an endpoint constraint, an integral cost
/// normalised by duration and an endpoint cost normalised by a displacement.
inline Problem pendulumEverything() {
  auto plant = makePendulum();
  ProblemBuilder b(plant);
  b.setTime({0.0, {0.5, 3.0}, 1.5});
  b.setBounds("th", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("om", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("th", {1.0, 1.0}, BoundsPart::Final);
  b.setGuess("c", 0.4);
  b.setGuess("a", 0.3);
  b.setGuess("u", 2.0);
  const auto pl = plant->pointLayout();
  const auto el = plant->endpointLayout();
  b.addPathConstraint({"speed", makeLinearFunction(pl.size(),
                                                   {{0.0, {{pl.x(1), 1.0}}},
                                                    {0.1, {{pl.u(0), 1.0}, {pl.x(0), 0.5}, {pl.t(), 0.2}}}},
                                                   "om_and_mix"),
                       {-15.0, -30.0}, {15.0, 30.0}});
  b.addEndpointConstraint({"rest", makeLinearFunction(el.size(),
                                                      {{0.0, {{el.xf(1), 1.0}, {el.uf(0), 0.1}}}},
                                                      "om_f"),
                           {-5.0}, {5.0}});
  // point constraints inside an interval (tau 0.37), on the K = 3 node (1/3) and on the K = 4
  // node / K = 1 output (0.5)
  for (double tau : {0.37, 1.0 / 3.0, 0.5})
    b.addPointConstraint({"event", tau,
                          makeLinearFunction(pl.size(),
                                             {{0.0, {{pl.x(0), 1.0}, {pl.x(1), 0.2}, {pl.u(0), 0.1},
                                                     {pl.t(), 0.3}, {pl.p(1), 0.4}}}},
                                             "event"),
                          {-20.0}, {20.0}});
  CostTerm effort{"effort", 0.7, CostKind::Integral,
                  makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}, {pl.x(1), 0.3, 0.1}, {pl.t(), 0.2, 0.5}},
                               2.0, 0.0, "u^2 + om^2 + t^2"),
                  Normalisation::Duration};
  b.addCost(effort);
  CostTerm endc{"end", 0.5, CostKind::Endpoint,
                makePowerSum(el.size(), {{el.xf(1), 1.0, 0.0}, {el.p(0), 1.0, 1.0}, {el.tf(), 0.3, 1.0}},
                             2.0, 0.0, "om_f^2"),
                Normalisation::Displacement,
                makeLinearFunction(el.size(), {{2.0, {{el.xf(0), 1.0}, {el.x0(0), -1.0}, {el.tf(), 0.5}}}},
                                   "travel")};
  b.addCost(endc);
  return b.build();
}

}  // namespace dynopt::shooting_test
