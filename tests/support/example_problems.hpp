#pragma once
// Known-answer problems built in C++ (shared by tests and benchmarks).
#include <cmath>

#include "engine/ocp/functions.hpp"
#include "engine/ocp/problem.hpp"
#include "tasks/examples/example_plants.hpp"

namespace dynopt::known {

/// Minimum effort rest-to-rest unit transfer in 1 s: J* = 12.
inline Problem doubleIntegrator() {
  auto plant = tasks::makeDoubleIntegrator();
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("x", {1.0, 1.0}, BoundsPart::Final);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Final);
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 1.0, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}}, 2.0, 0.0, "u^2")});
  return b.build();
}

/// Brachistochrone to x_f = 1 with y_f free and free final time: T* = sqrt(pi / g).
inline Problem brachistochrone() {
  auto plant = tasks::makeBrachistochrone();
  ProblemBuilder b(plant);
  b.setTime({0.0, {0.1, 2.0}, 0.5});
  b.setBounds("*", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("theta", {-0.5 * M_PI, M_PI}, BoundsPart::Initial);
  b.setBounds("x", {1.0, 1.0}, BoundsPart::Final);
  const auto el = plant->endpointLayout();
  b.addCost({"time", 1.0, CostKind::Endpoint,
             makeLinearFunction(el.size(), {{0.0, {{el.tf(), 1.0}}}}, "tf")});
  return b.build();
}
inline double brachistochroneTime() { return std::sqrt(M_PI / 9.80665); }

/// Goddard rocket, COPS 3.0 (Dolan, Moré & Munson 2004, ANL/MCS-TM-246): maximise h(tf);
/// published optimum h(tf) = 1.01283.
inline Problem goddard() {
  auto plant = tasks::makeGoddard();
  ProblemBuilder b(plant);
  b.setTime({0.0, {0.05, 1.0}, 0.2});
  b.setBounds("h", {1.0, 1.0}, BoundsPart::Initial);
  b.setBounds("v", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("m", {1.0, 1.0}, BoundsPart::Initial);
  b.setBounds("m", {0.6, 0.6}, BoundsPart::Final);
  const auto el = plant->endpointLayout();
  b.addCost({"altitude", -1.0, CostKind::Endpoint,
             makeLinearFunction(el.size(), {{0.0, {{el.xf(0), 1.0}}}}, "h_f")});
  return b.build();
}

/// Bryson & Ho (1975, sec. 3.11) state-constrained double integrator: x <= l = 1/9 as a path
/// constraint; J* = 4 / (9 l) = 4 for the cost 0.5 * integral u^2.
inline Problem brysonDenham() {
  auto plant = tasks::makeDoubleIntegrator();
  ProblemBuilder b(plant);
  b.setTime({0.0, {1.0, 1.0}});
  b.setBounds("x", {0.0, 0.0}, BoundsPart::Initial);
  b.setBounds("v", {1.0, 1.0}, BoundsPart::Initial);
  b.setBounds("x", {0.0, 0.0}, BoundsPart::Final);
  b.setBounds("v", {-1.0, -1.0}, BoundsPart::Final);
  const auto pl = plant->pointLayout();
  b.addCost({"effort", 0.5, CostKind::Integral,
             makePowerSum(pl.size(), {{pl.u(0), 1.0, 0.0}}, 2.0, 0.0, "u^2")});
  b.addPathConstraint({"x_max", makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}}, "x"),
                       {-kInf}, {1.0 / 9.0}});
  return b.build();
}

}  // namespace dynopt::known
