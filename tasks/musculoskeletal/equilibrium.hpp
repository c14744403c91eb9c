#pragma once
/// \file equilibrium.hpp
/// The static start state of a musculoskeletal task, as a task fragment (the library side of
/// `dynopt model equilibrium`, whose options are parsed in app/cmd_model_equilibrium.cpp).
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
#include <utility>
#include <vector>

namespace dynopt::tasks {

/// What to solve: the model, the pose and the weights (units as the command's options state).
struct EquilibriumRequest {
  std::string model_file;
  std::string pose_file;  ///< CSV / .sto whose first row gives coordinates (rad or m); optional
  std::vector<std::pair<std::string, double>> q;  ///< single coordinate values (rad or m)
  std::vector<std::string> free;      ///< globs of free coordinates; empty = the root joint's
  std::vector<std::string> reserves;  ///< globs of coordinates with an ideal moment actuator
  double reserve_force = 100.0;   ///< reserve optimal force (N m or N)
  double reserve_weight = 1.0;    ///< cost weight of the reserves (per unit control^2)
  double free_weight = 1e-2;      ///< weight of the free coordinates (per rad^2 or m^2)
  double hold_weight = 0.0;       ///< weight of the held coordinates; 0 = held exactly
  double min_activation = 0.01;   ///< lower bound of activations and excitations, in [0, 1)
  double start_activation = -1.0; ///< activations the solve starts from; < 0 = the lower bound
  std::string command_line;       ///< recorded in the fragment's header
};

/// The solved fragment: its text (header and `initial:` map), whether the solve converged, and
/// one-line summaries of both stages for the command's messages.
struct EquilibriumFragment {
  bool converged = false;
  std::string text;
  std::string stage1;
  std::string summary;
};

/// Solves the two stages (first with a heavily weighted reserve on every coordinate, always
/// feasible; then as asked from that point). \throws InputError for a bad model, pose or glob.
EquilibriumFragment solveEquilibriumFragment(const EquilibriumRequest& request);

}  // namespace dynopt::tasks
