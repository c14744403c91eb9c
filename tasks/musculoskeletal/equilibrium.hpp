#pragma once
/// \file equilibrium.hpp
/// `dynopt model equilibrium`: the static start state of a musculoskeletal task, written as a task
/// fragment.
///
/// Given a model file and a pose (coordinate values from a CSV / .sto file's first row and/or
/// `--q NAME=VALUE`), the pose is lowered until the contacts carry the body weight
/// (lowerToCarryWeight) and the static equilibrium with free activations is solved
/// (solveStaticEquilibrium with `free_activations`): velocities zero, every generalised force
/// balanced (gravity, contacts, muscles, passive moments), every elastic tendon at its isometric
/// equilibrium, and the activations (= excitations) minimal in the sense of
/// \f$\min \sum_m a_m^2 + \sum_j w_j (q_j - q^{pose}_j)^2\f$. Held coordinates (those the pose
/// gives, except the free ones) get the weight `--hold-weight` (per rad^2 or m^2), free ones
/// (`--free GLOB`, default the root joint's coordinates) 1e-2.
///
/// Output: a YAML fragment `{initial: {q/...: value, v/...: 0, a/...: value, ft/...: value}}`
/// to be included under a task's `problem:` map, with a header that records the command, the
/// ground force against body weight, the largest activation and the residuals.
#include <string>
#include <vector>

namespace dynopt::tasks {

/// Runs the command; args exclude the command word. Returns the exit code (0, 2 bad input,
/// 3 no equilibrium found).
int equilibriumMain(const std::vector<std::string>& args);

}  // namespace dynopt::tasks
