#pragma once
/// \file resimulate.hpp
/// The dynamic-consistency check of a solved musculoskeletal motion: its controls (linear
/// through the solution's rows) integrated by CVODES (tasks::simulate, the integrator of
/// `dynopt simulate`) from the solution's state at t0 over [t0, tf]. For a plant with
/// `implicit_multibody` (accelerations qdd/* as controls, the inverse-dynamics residual a
/// constraint) the integration uses the explicit forward dynamics of the same model and
/// options, the qdd/* controls unused: the physics is integrated, not the optimiser's
/// accelerations. Used by the jump metrics (apex height) and the walk metrics (pelvis path).
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bodies/models/musculoskeletal_plant.hpp"
#include "engine/io/trajectory.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/simulate.hpp"

namespace dynopt::tasks {

struct Resimulation {
  /// The explicit-dynamics setup when the run's plant is implicit (else null: the run's setup
  /// was integrated). Shared, so that `setup` stays valid when the result is moved.
  std::shared_ptr<const MusculoskeletalSetup> explicit_setup;
  const MusculoskeletalSetup* setup = nullptr;  ///< the setup that was integrated
  SimulationResult result;  ///< its trajectory's times are the solution's (start at t0)
  std::string method;       ///< one sentence for the metrics files

  const bodies::MusculoskeletalPlant& plant() const { return *setup->plant; }
};

/// Integrates the solution `tr` (its columns named by state_names and control_names, as a run
/// folder's trajectory is) of a run whose plant was made with `options`; `rows` output
/// intervals over [t0, tf].
/// \throws InternalError when `tr` lacks a state or control of the integrated plant
Resimulation resimulateSolution(const MusculoskeletalSetup& run,
                                const bodies::MusculoskeletalPlantOptions& options,
                                const Trajectory& tr, int rows = 400);

/// The block the metrics files open with: method, completed, failure (when not completed),
/// seconds (wall time of the integration), steps (CVODES's), rows (of the simulated trajectory).
nlohmann::ordered_json resimulationHeader(const Resimulation& r);

/// The largest |simulated - solution| over the states `names` at the solution's rows up to
/// the simulation's last time (the simulation interpolated linearly), and the state where it
/// occurred; with `euclidean`, the largest Euclidean norm over `names` taken together (e.g. the
/// distance between two positions of a point). 0 and "" when no row or name is compared.
struct StateDifference {
  double value = 0.0;
  std::string at;  ///< state name (or the first of `names` with euclidean)
  double time = 0.0;  ///< s, row where it occurred
};
StateDifference largestDifference(const Trajectory& simulated, const Trajectory& solution,
                                  const std::vector<std::string>& names, bool euclidean = false);

}  // namespace dynopt::tasks
